# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.design import DesignSettings
from smmdesign.environment import Environment
from smmdesign.metric import MetricSettings, SmmSettings
from smmdesign.optimize.landscape import LandscapeSettings
from smmdesign.robot.settings import RobotSettings
from smmdesign.study.landscape_study import landscape_shard
from smmdesign.study.rule_log import logged

smk = snakemake  # noqa: F821  (injected by Snakemake)
p = smk.params

with logged(smk.log[0]):
    landscape_shard(RobotSettings.from_config(p.robot), Environment.from_config(p.environment),
                    SmmSettings.from_config(p.smm), MetricSettings.from_config(p.metric),
                    DesignSettings.from_config(p.design), LandscapeSettings.from_config(p.landscape),
                    int(smk.wildcards.shard), smk.input.taskset, smk.output[0])
