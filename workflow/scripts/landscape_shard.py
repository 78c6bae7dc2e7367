# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.design import DesignSettings
from smmdesign.optimize.landscape import LandscapeSettings
from smmdesign.study.landscape_study import landscape_shard
from smmdesign.study.rule_log import logged
from smmdesign.study_model import StudyModel

smk = snakemake  # noqa: F821  (injected by Snakemake)
p = smk.params

with logged(smk.log[0]):
    landscape_shard(StudyModel.from_config(dict(p.items())), DesignSettings.from_config(p.design),
                    LandscapeSettings.from_config(p.landscape), int(smk.wildcards.shard),
                    smk.input.taskset, smk.output[0])
