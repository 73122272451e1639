site_name: HRRT safety graph
site_description: A ROS 2 Jazzy node graph for safety-aware robot execution, built on human-robot red teaming.
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  tools/
  assets/javascripts/README.md

theme:
  name: material
  font: false          # no Google Fonts: the site is read offline
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - toc.follow

plugins:
  - search             # built into mkdocs-material; works offline

validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn

markdown_extensions:
  - admonition
  - attr_list
  - def_list
  - footnotes
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.superfences:
      custom_fences:
        - name: mermaid
          class: mermaid
          format: !!python/name:pymdownx.superfences.fence_code_format

extra_javascript:
  - assets/javascripts/mermaid.min.js

nav:
  - Home: index.md
  - Quick start: quickstart.md
  - Architecture: architecture.md
  - Hazard detection: hazard-detection.md
  - Executor and fail-safe: executor.md
  - Trials: trials.md
  - Scenarios and the fast loop: scenarios.md
  - Falsification search: falsification.md
  - Red teaming and planning: red-teaming.md
  - Reliability and security: reliability-security.md
  - Benchmarks: benchmarks.md
  - Results: results.md
  - Limits: limits.md
  - History: history.md
