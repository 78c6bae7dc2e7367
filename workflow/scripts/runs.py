# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.study.optimizer_study import runs
from smmdesign.study.rule_log import logged
from smmdesign.study_model import StudyModel

smk = snakemake  # noqa: F821  (injected by Snakemake)

with logged(smk.log[0]):
    runs(StudyModel.from_config(dict(smk.params.items())), list(smk.input.designs),
         smk.input.train, list(smk.input.heldout), smk.output[0])
