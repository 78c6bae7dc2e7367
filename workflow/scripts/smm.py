# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign import study

snakemake = snakemake  # noqa: F821  (injected by Snakemake)

with study.logged(snakemake.log[0]):
    study.evaluate(
        snakemake.config,
        method=snakemake.wildcards.method,
        taskset_name=snakemake.wildcards.taskset,
        design=snakemake.input.design,
        taskset=snakemake.input.taskset,
        smm=snakemake.output.smm,
        summary=snakemake.output.summary,
    )
