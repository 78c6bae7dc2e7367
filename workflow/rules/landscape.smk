# The design landscape: a sub-grid of the design space swept in shards (config `landscape`).


rule landscape_shard:
    input:
        taskset=res("tasks/train.h5"),
    output:
        res("landscape/shards/{shard}.h5"),
    params:
        **model_params(study=True, design_exclude=("expert",)),
        landscape=section("landscape"),
        code=code("landscape_shard"),
    log:
        res("logs/landscape/{shard}.log"),
    benchmark:
        res("benchmarks/landscape/{shard}.tsv")
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/landscape_shard.py"


rule landscape:
    input:
        shards=expand(res("landscape/shards/{shard}.h5"), shard=SHARDS),
    output:
        res("landscape/landscape.h5"),
    params:
        design=section("design", exclude=("expert",)),
        code=code("landscape"),
    log:
        res("logs/landscape/landscape.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/landscape.py"


rule landscape_figure:
    input:
        landscape=res("landscape/landscape.h5"),
        designs=expand(res("designs/{method}.json"), method=METHODS),
        train=res("tasks/train.h5"),
    output:
        figure=report(
            res("figures/landscape.png"),
            caption="../report/landscape.rst",
            category="Optimizer study",
        ),
        summary=res("landscape/summary.md"),
    params:
        **model_params(study=True),
        code=code("landscape_figure"),
    log:
        res("logs/landscape/figure.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/landscape_figure.py"
