# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.study.evaluation import evaluate
from smmdesign.study.rule_log import logged
from smmdesign.study_model import StudyModel

smk = snakemake  # noqa: F821  (injected by Snakemake)

with logged(smk.log[0]):
    evaluate(StudyModel.from_config(dict(smk.params.items())), method=smk.wildcards.method,
             taskset_name=smk.wildcards.taskset, design=smk.input.design,
             taskset=smk.input.taskset, smm=smk.output.smm, summary=smk.output.summary)
