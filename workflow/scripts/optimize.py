# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
# Everything sits under the __main__ guard: PSO workers are spawned processes that re-import
# this file (as __mp_main__), where the injected `snakemake` object does not exist.
from smmdesign import study

if __name__ == "__main__":
    smk = snakemake  # noqa: F821  (injected by Snakemake)
    with study.logged(smk.log[0]):
        study.optimize(
            smk.config,
            metric=smk.wildcards.metric,
            taskset=smk.input.taskset,
            design=smk.output.design,
            history=smk.output.history,
            cache=smk.params.cache,
            threads=smk.threads,
        )
