# The documentation site: `mkdocs serve` to read it locally, `mkdocs build --strict` (CI) to
# check every link and reference. The CLI and scenario references are generated from the
# code (docs/hooks.py), the API reference from the docstrings (mkdocstrings).
site_name: ehubsim
site_description: Multi-modal trips through shared e-mobility hubs in Eclipse SUMO
repo_url: https://github.com/ehubsim/ehubsim
docs_dir: docs
site_dir: site
exclude_docs: |
  hooks.py
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
hooks:
  - docs/hooks.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            members_order: source
            show_if_no_docstring: false
validation:
  omitted_files: warn
  absolute_links: info
  unrecognized_links: warn
  anchors: warn
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
nav:
  - Home: index.md
  - User guide:
      - The guide: GUIDE.md
      - Your own city: CITY.md
      - Operators: OPERATORS.md
      - "Study: operators at 3x demand": operations/report.md
      - The plan is the ride: PLAN_IS_THE_RIDE.md
  - Reference:
      - Command line: reference/cli.md
      - Scenario file: reference/scenario.md
      - Python API: reference/api.md
  - The model: MODEL.md
  - Reproduction:
      - The Dublin study reproduced: REPRODUCTION.md
      - "Study: cost and modes": reproduction/cost_and_modes/report.md
      - "Study: the modified Dijkstra": reproduction/dijkstra/report.md
      - "Study: MILP times": reproduction/milp_time/report.md
      - "Study: state of charge": reproduction/soc/report.md
      - "Study: the 10-hub split's sensitivity": reproduction/sensitivity/report.md
      - "How the reproduction was made": reproduction/run_all.md
  - Benchmarks: BENCHMARKS.md
  - Known gaps: KNOWN_GAPS.md
  - Changelog: CHANGELOG.md
