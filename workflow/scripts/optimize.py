# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
# Everything sits under the __main__ guard: PSO workers are spawned processes that re-import
# this file (as __mp_main__), where the injected `snakemake` object does not exist.
from smmdesign.design import DesignSettings
from smmdesign.environment import Environment
from smmdesign.metric import MetricSettings, SmmSettings
from smmdesign.optimize.pso import PsoSettings
from smmdesign.robot.settings import RobotSettings
from smmdesign.study.optimization import optimize
from smmdesign.study.rule_log import logged

if __name__ == "__main__":
    smk = snakemake  # noqa: F821  (injected by Snakemake)
    p = smk.params
    with logged(smk.log[0]):
        optimize(RobotSettings.from_config(p.robot), Environment.from_config(p.environment),
                 SmmSettings.from_config(p.smm), MetricSettings.from_config(p.metric),
                 DesignSettings.from_config(p.design),
                 PsoSettings.from_config(p.pso), metric=smk.wildcards.metric,
                 taskset=smk.input.taskset, design=smk.output.design,
                 history=smk.output.history, cache=p.cache, threads=smk.threads)
