format: jb-book
root: book/intro
options:
  numbered: true
parts:
  - caption: The rigid linkage
    chapters:
      - file: book/kinematics
  - caption: Appendices
    chapters:
      - file: book/nomenclature
      - file: book/api
      - file: book/references
