# Every design on every task set through the SMM pipeline, then the metrics table.


rule smm:
    input:
        design=res("designs/{method}.json"),
        taskset=res("tasks/{taskset}.h5"),
    output:
        smm=res("smm/{method}/{taskset}.h5"),
        summary=res("evaluation/{method}/{taskset}.json"),
    params:
        **model_params(),
        code=code("smm"),
    log:
        res("logs/smm/{method}/{taskset}.log"),
    benchmark:
        res("benchmarks/smm/{method}/{taskset}.tsv")
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/smm.py"


rule metrics:
    input:
        designs=expand(res("designs/{method}.json"), method=METHODS),
        summaries=expand(
            res("evaluation/{method}/{taskset}.json"), method=METHODS, taskset=TASKSETS
        ),
    output:
        csv=report(
            res("evaluation/metrics.csv"),
            caption="../report/metrics.rst",
            category="Evaluation",
        ),
        table=res("evaluation/table.md"),
    params:
        code=code("metrics"),
    log:
        res("logs/evaluation/metrics.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/metrics.py"
