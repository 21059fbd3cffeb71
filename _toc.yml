# Table of contents. The chapters mirror the sections of the paper.
format: jb-book
root: book/intro
parts:
  - caption: The paper, section by section
    chapters:
      - file: book/coordinates
      - file: book/singularities
      - file: book/cusps
      - file: book/assembly_modes
      - file: book/conclusions
  - caption: Checking the paper
    chapters:
      - file: book/checking
  - caption: Explorers
    chapters:
      - file: notebooks/deltoid_explorer
      - file: notebooks/slice_explorer
      - file: notebooks/assembly_mode_explorer
      - file: notebooks/path_explorer
  - caption: Reference
    chapters:
      - file: book/api
      - file: book/references
