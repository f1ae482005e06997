# Table of contents: one executed notebook per chapter, in the order of the report; chapters and figures numbered.
format: jb-book
root: book/00_course
options:
  numbered: true
chapters:
  - file: book/01_introduction
  - file: book/02_equations_of_motion
  - file: book/03_seaway
  - file: book/04_craft
  - file: book/05_nonlinear_forces
  - file: book/06_controller
  - file: book/07_nfd
  - file: book/07b_build_your_own_nfd
  - file: book/07c_reference_programs
  - file: book/08_scenario1
  - file: book/09_scenario2
  - file: book/10_scenario3
  - file: book/11_eqlin_discrepancy
  - file: book/12_beyond
    sections:
      - file: book/12b_atlas
  - file: book/13_errata
  - file: book/14_performance
