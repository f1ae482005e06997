"""Equivalent mutants of swathlib/linear.py: (original line, mutated line) -> why no result can change.

Read by tests/mutation/mutants.py. Lines are compared stripped of leading/trailing blanks, as `mutmut show`
prints them. Add an entry only after reading the code: say why the change cannot alter any result.
"""
LINES: dict[tuple[str, str], str] = {
}
