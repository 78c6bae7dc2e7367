# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign import study

snakemake = snakemake  # noqa: F821  (injected by Snakemake)

with study.logged(snakemake.log[0]):
    study.figures(
        snakemake.input.metrics,
        success_rate=snakemake.output.success_rate,
        manipulability_density=snakemake.output.manipulability_density,
        md_vs_sr=snakemake.output.md_vs_sr,
    )
