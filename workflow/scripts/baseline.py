# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
# Everything sits under the __main__ guard: restart workers are spawned processes that re-import
# this file (as __mp_main__), where the injected `snakemake` object does not exist.
from smmdesign.design import DesignSettings
from smmdesign.optimize.baseline_settings import BaselineSettings
from smmdesign.study.baseline_design import baseline
from smmdesign.study.rule_log import logged
from smmdesign.study_model import StudyModel

if __name__ == "__main__":
    smk = snakemake  # noqa: F821  (injected by Snakemake)
    p = smk.params
    with logged(smk.log[0]):
        baseline(StudyModel.from_config(dict(p.items())), DesignSettings.from_config(p.design),
                 BaselineSettings.from_config(p.baseline), smk.input.taskset, smk.output[0],
                 threads=smk.threads, method=smk.wildcards.method,
                 pso_design=smk.input.get("pso"))
