# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.study.landscape_study import landscape_figure
from smmdesign.study.rule_log import logged
from smmdesign.study_model import StudyModel

smk = snakemake  # noqa: F821  (injected by Snakemake)

with logged(smk.log[0]):
    landscape_figure(StudyModel.from_config(dict(smk.params.items())), smk.input.landscape,
                     list(smk.input.designs), smk.input.train, figure=smk.output.figure,
                     summary=smk.output.summary)
