# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign import study

snakemake = snakemake  # noqa: F821  (injected by Snakemake)

with study.logged(snakemake.log[0]):
    study.expert(snakemake.config, snakemake.input.taskset, snakemake.output[0])
