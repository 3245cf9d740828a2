# The documentation site: `mkdocs serve` (live, http://127.0.0.1:8000 by default: pass
# -a 127.0.0.1:8001 while the app runs) or `mkdocs build --strict` (what scripts/test.sh runs;
# any warning, a broken link or anchor or a missing reference, fails it). Needs the docs extra.
site_name: SwarmAtlas
site_description: Discover the emergent behaviours of heterogeneous swarms of computation-free robots
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - navigation.footer
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      toggle: { icon: material/weather-night, name: Dark theme }
    - scheme: slate
      toggle: { icon: material/weather-sunny, name: Light theme }

# every link and anchor checked: a warning fails the strict build
validation:
  omitted_files: warn
  not_found: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

exclude_docs: |
  /hooks/

hooks:
  - docs/hooks/reference.py

markdown_extensions:
  - tables
  - admonition
  - attr_list
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.details

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [backend]
          options:
            extensions:
              - docs/hooks/rst_roles.py:RstRoles
            docstring_style: google
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_symbol_type_heading: true
            members_order: source
            heading_level: 2
            merge_init_into_class: true
            show_if_no_docstring: false
            filters: ["!^_"]

# Pages written by the other branches go in here when they land: one line each (see the
# comments); a page in docs/ that is not listed is reported by the strict build, so list it.
nav:
  - Home: index.md
  - Getting started:
      - Install and run: install.md
      - Concepts: concepts.md
      - The app: app.md
  - Modes:
      - HIL-NS: modes/hil-ns.md
      - Swarm Chemistry: modes/swarm-chemistry.md
      - HIL-Rand: modes/hil-rand.md
      - Automated: modes/automated.md
      - Guided: modes/guided.md
      - Playground: modes/playground.md
      - Gallery: modes/gallery.md
      - Beyond two types: beyond-two-types.md
  - Tasks:
      - Run a study: tasks/study.md
      - Run on a cluster with Dask: tasks/cluster.md
      - Train a representation: tasks/train.md
      - Search and cluster from the command line: tasks/search.md
      - Export and import a taxonomy: tasks/taxonomy.md
      - Robustness: robustness.md
      - Exports: exports.md
      - Open in swarmsim: swarmsim.md
      - Share results: sharing.md
  - Reference:
      - Python API in ten lines: python-api.md
      - Command line: reference/cli.md
      - REST API: reference/rest-api.md
      - Representations: reference/representations.md
      - Capability models: capability-models.md
      - Pictures and CLI under a model: model-renders.md
      - Representations, chemistry and sweeps under a model: models-in-representations.md
      - Models in the browser: models-in-the-browser.md
      - Models in sessions, store and API: models-in-sessions.md
      - The general simulator: general-simulator.md
      - Searching other models: models-in-search.md
      - The simulator: reference/simulator.md
      - Python API reference:
          - swarmatlas.sim.simulate: reference/python/simulate.md
          - swarmatlas.genome: reference/python/genome.md
          - swarmatlas.gallery: reference/python/gallery.md
          - swarmatlas.search: reference/python/search.md
          - swarmatlas.clustering: reference/python/clustering.md
          - swarmatlas.representations: reference/python/representations.md
  - Benchmarks: benchmarks.md
  - Contributing:
      - Development: development.md
      - Module contracts: INTERFACES.md
      - The gallery, seed by seed: gallery-review.md
