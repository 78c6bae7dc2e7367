# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.design import DesignSettings
from smmdesign.study.expert_design import expert
from smmdesign.study.rule_log import logged
from smmdesign.study_model import StudyModel

smk = snakemake  # noqa: F821  (injected by Snakemake)
p = smk.params

with logged(smk.log[0]):
    expert(StudyModel.from_config(dict(p.items())), DesignSettings.from_config(p.design),
           smk.input.taskset, smk.output[0])
