# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.study.optimizer_study import pareto
from smmdesign.study.rule_log import logged
from smmdesign.study_model import StudyModel

smk = snakemake  # noqa: F821  (injected by Snakemake)
p = smk.params

with logged(smk.log[0]):
    pareto(StudyModel.from_config(dict(p.items())), list(p.caches), smk.input.landscape,
           list(smk.input.designs), smk.input.train, csv=smk.output.csv,
           figure=smk.output.figure)
