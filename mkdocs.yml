site_name: smmdesign
site_description: Where to mount robot arms, scored on exact self-motion manifolds (Guri & Kantor).
docs_dir: docs
site_dir: site
strict: true
# Offline build: no plugin that fetches, no remote fonts, no analytics.
theme:
  name: material
  font: false
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - toc.follow
  palette:
    scheme: default
    primary: teal
extra_css:
  - stylesheets/extra.css
hooks:
  - tools/docs_config_reference.py
  - tools/docs_include_tables.py
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            show_submodules: false
            members_order: source
            filters: ["!^_"]
            heading_level: 2
            # Google-style "a, b: ..." groups several parameters in one entry.
            docstring_options: {warn_unknown_params: false, warn_missing_types: false}
markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.superfences
  - pymdownx.highlight
# Tables copied from a run, included into the pages by tools/docs_include_tables.py.
exclude_docs: |
  /table.md
  /arms.md
  /landscape.md
  /fidelity.md
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - The method: method.md
  - Configuration: configuration.md
  - Workflow and outputs: workflow.md
  - File layouts: layouts.md
  - Your own application: extending.md
  - Results: results.md
  - Performance: performance.md
  - Fidelity: fidelity-study.md
  - Architecture: architecture.md
  - API reference:
      - Overview: api/index.md
      - api/robot.md
      - api/environment.md
      - api/task.md
      - api/design.md
      - api/smm.md
      - api/metric.md
      - api/optimize.md
      - api/evaluate.md
      - api/fidelity.md
      - api/render.md
      - api/plots.md
