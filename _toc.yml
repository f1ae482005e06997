# Table of contents: one executed notebook per chapter, in the order of the report.
format: jb-book
root: book/intro
