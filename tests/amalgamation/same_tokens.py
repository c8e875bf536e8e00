#!/usr/bin/env python3
"""Fails unless two preprocessed translation units are the same program text.

tests/amalgamation/umbrella.cpp is preprocessed twice, with include/ and with single_include/ on
the include path. The preprocessor drops comments, directives and include guards, so what is left
is exactly what the compiler compiles; only the blank lines that stand for dropped lines differ.
Equal texts mean every program that includes <tempo/tempo.hpp> compiles to the same thing from
either edition, which is what running the unit tests a second time against the single header
used to show. (tempo uses no __FILE__, __LINE__ or source_location, which would differ.)
"""

import sys
from pathlib import Path


def program_lines(path):
    return [line.rstrip() for line in Path(path).read_text(encoding="utf-8").splitlines() if line.strip()]


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: same_tokens.py PREPROCESSED_FROM_INCLUDE PREPROCESSED_FROM_SINGLE_INCLUDE")
    from_include, from_single = (program_lines(path) for path in sys.argv[1:])
    for number, (ours, theirs) in enumerate(zip(from_include, from_single), start=1):
        if ours != theirs:
            sys.exit(f"the single header differs from include/ at non-blank line {number} of the "
                     f"preprocessed text:\n  include/:        {ours[:200]}\n  single_include/: {theirs[:200]}\n"
                     f"(both texts: {sys.argv[1]}, {sys.argv[2]})")
    if len(from_include) != len(from_single):
        sys.exit(f"the single header's preprocessed text has {len(from_single)} non-blank lines, "
                 f"include/'s {len(from_include)}")
    print(f"same program text from both editions: {len(from_include)} non-blank lines")


if __name__ == "__main__":
    main()
