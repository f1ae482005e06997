# Table of contents: one executed notebook per chapter, in the order of the report.
format: jb-book
root: book/01_introduction
chapters:
  - file: book/03_seaway
  - file: book/06_controller
