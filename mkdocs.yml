site_name: specloco
site_description: "Specification-driven locomotion learning: LLM-proposed STL specs, fitted on expert data, as a PPO reward for the Barkour vB quadruped in MuJoCo MJX."
docs_dir: docs
site_dir: site
# README.md links into docs/ by relative path (they work on the repository's web page); the site has
# its own home page, docs/index.md.
strict: true
validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - toc.follow
  palette:
    - scheme: default
      toggle:
        icon: material/brightness-7
        name: Dark mode
    - scheme: slate
      toggle:
        icon: material/brightness-4
        name: Light mode

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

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
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: false
            heading_level: 2

nav:
  - Home: index.md
  - Getting started:
      - Installing and upgrading: installing.md
      - The pipeline: pipeline.md
      - Architecture: architecture.md
  - Specifications:
      - Spec language: spec-language.md
      - Signals: signals.md
      - LLM answers in any notation: llm-notations.md
      - LLM layer and Text2Reward: llm.md
      - Experts, fitting, filtering, audit: fitting.md
  - Learning:
      - Training and rewards: training.md
      - Distillation and fine-tuning: distillation.md
  - Results:
      - Evaluation and reports: evaluation.md
      - Experiments and Ray: experiments.md
      - Faults and resuming: faults.md
      - GPUs and clusters: gpu.md
      - Benchmarks: benchmarks.md
  - Reference:
      - Python API: api.md
      - Python API examples: examples.md
      - Package layout: layout.md
