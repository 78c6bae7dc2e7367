# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign import study

snakemake = snakemake  # noqa: F821  (injected by Snakemake)

with study.logged(snakemake.log[0]):
    study.convergence(
        dict(zip(snakemake.params.metrics, snakemake.input.histories, strict=True)),
        snakemake.output[0],
    )
