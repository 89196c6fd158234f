#!/usr/bin/env python3
"""The extremes matrix of doc/stability.md, from the tests themselves.

    python3 scripts/stability_table.py > table.md

reads tests/extremes/NAME.case (what the case is, its overrides) and the
reference summary NAME.output (what happened: exit code, pressure range,
fluid balance, bonds, detached nodes, the message) and prints a Markdown
table with one row per case.
"""
import glob
import os
import re
import sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def describe(case):
    comment, overrides = [], []
    for line in open(case):
        if line.startswith("#"):
            comment.append(line[1:].strip())
        elif line.startswith("set "):
            overrides.append("`" + line[4:].strip() + "`")
    return " ".join(comment), "<br>".join(overrides)


def outcome(output):
    text = open(output).read()
    code = re.search(r"^exit code (\d+)", text, re.M).group(1)
    what = {"0": "runs", "2": "refused (2)", "3": "stops (3)"}[code]
    facts = []
    for pattern, label in [(r"^p from (\S+) to (\S+) Pa", "p {} .. {} Pa"),
                           (r"^worst \|fluid balance error\| (\S+)", "balance {}"),
                           (r"^bonds broken (\d+)", "{} bonds broken"),
                           (r"^detached nodes at the end (\d+)", "{} detached")]:
        m = re.search(pattern, text, re.M)
        if m:
            facts.append(label.format(*m.groups()))
    message = re.search(r"^hfpd: (?:input|numerical) error: (.*)$", text, re.M)
    if message:
        first = message.group(1)
        facts.append("'" + (first[:110] + "...' " if len(first) > 110 else first + "'"))
    holds = len(re.findall(r": holds$", text, re.M))
    fails = len(re.findall(r": FAILS$", text, re.M))
    return what, "; ".join(facts), holds, fails


def main():
    cases = sorted(glob.glob(os.path.join(root, "tests", "extremes", "*.case")))
    print("| case | overrides | outcome | results | bounds asserted |")
    print("|---|---|---|---|---|")
    for case in cases:
        name = os.path.basename(case)[:-5]
        output = case[:-5] + ".output"
        if not os.path.exists(output):
            sys.exit(f"no reference for {name}")
        comment, overrides = describe(case)
        what, facts, holds, fails = outcome(output)
        print(f"| `{name}`: {comment} | {overrides} | {what} | {facts} | "
              f"{holds} hold{'' if not fails else f', {fails} FAIL'} |")


if __name__ == "__main__":
    main()
