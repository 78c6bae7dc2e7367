# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign import study

snakemake = snakemake  # noqa: F821  (injected by Snakemake)

with study.logged(snakemake.log[0]):
    study.optimize(
        snakemake.config,
        metric=snakemake.wildcards.metric,
        taskset=snakemake.input.taskset,
        design=snakemake.output.design,
        history=snakemake.output.history,
        cache=snakemake.params.cache,
        threads=snakemake.threads,
    )
