# Figures (seaborn) and pictures of the designs (PyBullet TinyRenderer).


rule figures:
    input:
        metrics=res("evaluation/metrics.csv"),
    output:
        success_rate=report(
            res("figures/success_rate.png"),
            caption="../report/success_rate.rst",
            category="Figures",
        ),
        manipulability_density=report(
            res("figures/manipulability_density.png"),
            caption="../report/manipulability_density.rst",
            category="Figures",
        ),
        md_vs_sr=report(
            res("figures/md_vs_sr.png"),
            caption="../report/md_vs_sr.rst",
            category="Figures",
        ),
        arm_arm=report(
            res("figures/arm_arm.png"),
            caption="../report/arm_arm.rst",
            category="Figures",
        ),
    params:
        code=code("figures"),
    log:
        res("logs/figures/figures.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/figures.py"


rule convergence:
    input:
        histories=expand(res("optimize/{metric}_history.csv"), metric=PSO_METRICS),
    params:
        metrics=PSO_METRICS,
        code=code("convergence"),
    output:
        report(
            res("figures/convergence.png"),
            caption="../report/convergence.rst",
            category="Figures",
        ),
    log:
        res("logs/figures/convergence.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/convergence.py"


rule render:
    input:
        design=res("designs/{method}.json"),
        taskset=res("tasks/train.h5"),
        summary=res("evaluation/{method}/train.json"),
    output:
        report(
            res("figures/designs/{method}.png"),
            caption="../report/design.rst",
            category="Designs",
            subcategory="{method}",
        ),
    params:
        robot=section("robot"),
        environment=section("environment"),
        render=section("render", exclude=("ghosts", "viewer_configs", "mesh_cell")),
        code=code("render"),
    log:
        res("logs/figures/designs/{method}.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/render.py"


rule designs_panel:
    input:
        designs=expand(res("designs/{method}.json"), method=METHODS),
        summaries=expand(res("evaluation/{method}/train.json"), method=METHODS),
        images=expand(res("figures/designs/{method}.png"), method=METHODS),
    output:
        report(
            res("figures/designs.png"),
            caption="../report/designs.rst",
            category="Designs",
        ),
    params:
        code=code("designs_panel"),
    log:
        res("logs/figures/designs.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/designs_panel.py"


rule smm_figure:
    input:
        smm=res("smm/{method}/train.h5"),
        taskset=res("tasks/train.h5"),
    output:
        figure=report(
            res("figures/smm/{method}.png"),
            caption="../report/smm.rst",
            category="Self-motion manifolds",
            subcategory="{method}",
        ),
        ghosts=report(
            res("figures/smm/{method}_ghosts.png"),
            caption="../report/ghosts.rst",
            category="Self-motion manifolds",
            subcategory="{method}",
        ),
    params:
        robot=section("robot"),
        environment=section("environment"),
        render=section("render", exclude=("inset", "viewer_configs", "mesh_cell")),
        code=code("smm_figure"),
    log:
        res("logs/figures/smm/{method}.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/smm_figure.py"


rule viewer:
    input:
        design=res("designs/{method}.json"),
        smm=res("smm/{method}/train.h5"),
        taskset=res("tasks/train.h5"),
    output:
        # Not embedded in the report (each viewer is megabytes of meshes): the caption of the
        # design's picture links it (workflow/report/design.rst).
        res("viewer/{method}.html"),
    params:
        robot=section("robot"),
        environment=section("environment"),
        render=section("render", exclude=("width", "height", "inset", "ghosts")),
        code=code("viewer"),
    log:
        res("logs/viewer/{method}.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/viewer.py"
