# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.design import DesignSettings
from smmdesign.environment import Environment
from smmdesign.metric import MetricSettings, SmmSettings
from smmdesign.robot.settings import RobotSettings
from smmdesign.study.expert_design import expert
from smmdesign.study.rule_log import logged

smk = snakemake  # noqa: F821  (injected by Snakemake)
p = smk.params

with logged(smk.log[0]):
    expert(RobotSettings.from_config(p.robot), Environment.from_config(p.environment),
           SmmSettings.from_config(p.smm), MetricSettings.from_config(p.metric),
           DesignSettings.from_config(p.design), smk.input.taskset, smk.output[0])
