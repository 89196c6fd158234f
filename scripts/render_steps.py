#!/usr/bin/env python3
"""Render the tutorial steps as Markdown pages, as deal.II renders its own.

Each examples/step-N/step-N.cc becomes doc/steps/step-N.md: its comment
blocks are the prose (a '// @sect3{Title}' line a heading, @sect4 one
level lower), the code between them goes into fenced c++ blocks, and the
step's .prm is appended. doc/steps/README.md is the index: one line per
step with its title, the first line of its .cc file
("// step-N: what it does").

    python3 scripts/render_steps.py          # from the repository's root
    python3 scripts/render_steps.py --check  # exit 1 if a page is stale

Python 3 standard library only.
"""

import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SECTION = re.compile(r"^@sect([34])\{(.*)\}\s*$")
# The first line of a step, "// step-N: what it does", is its title.
TITLE = re.compile(r"^// (step-\d+): (.*)$")


def blocks(source):
    """Split C++ source into ('prose', lines) and ('code', lines) blocks.

    A line whose first non-blank characters are '//' is prose (deal.II's
    convention: comments between code are the text); everything else is
    code. Blank lines stay with the block they are in; a comment at the end
    of a code line stays in the code.
    """
    result = []
    for line in source.splitlines():
        stripped = line.strip()
        if stripped in ("// clang-format off", "// clang-format on"):
            continue  # they keep printed output in the comments unwrapped
        if stripped.startswith("//"):
            text = stripped[2:]
            kind, value = "prose", text[1:] if text.startswith(" ") else text
        else:
            kind, value = "code", line.rstrip()
        if kind == "code" and not value and (not result or result[-1][0] == "prose"):
            # A blank line after prose separates; it is no code.
            result.append(("code", []))
            continue
        if not result or result[-1][0] != kind:
            result.append((kind, []))
        result[-1][1].append(value)
    return [(kind, lines) for kind, lines in result if any(l.strip() for l in lines)]


def prose_to_markdown(lines):
    out = []
    for line in lines:
        match = SECTION.match(line.strip())
        if match:
            level = "##" if match.group(1) == "3" else "###"
            title = re.sub(r"</?code>", "`", match.group(2))
            out += ["", f"{level} {title}", ""]
        else:
            out.append(re.sub(r"</?code>", "`", line))
    return out


def trim(lines):
    while lines and not lines[0].strip():
        lines = lines[1:]
    while lines and not lines[-1].strip():
        lines = lines[:-1]
    return lines


def title_and_body(step_dir):
    """The step's one-line title and the source after it."""
    source = (step_dir / f"{step_dir.name}.cc").read_text()
    first, _, rest = source.partition("\n")
    match = TITLE.match(first)
    if match:
        return match.group(2).strip(), rest
    return "", source


def collapse_blank_lines(lines):
    out = []
    for line in lines:
        if line.strip() or (out and out[-1].strip()):
            out.append(line)
    return out


def render(step_dir):
    name = step_dir.name
    title, source = title_and_body(step_dir)
    out = [f"# {name}: {title}" if title else f"# {name}", ""]
    out.append(
        f"*Rendered from `examples/{name}/{name}.cc` by "
        "`scripts/render_steps.py`; edit the program, not this page.*"
    )
    out.append("")
    for kind, lines in blocks(source):
        if kind == "prose":
            out += trim(prose_to_markdown(lines)) + [""]
        else:
            # The indentation stays as in the file, as on deal.II's pages: a
            # block inside a function reads as its continuation.
            out += ["```c++"] + trim(lines) + ["```", ""]
    prm = step_dir / f"{name}.prm"
    if prm.exists():
        out += [f"## The parameter file `{name}.prm`", "", "```"]
        out += trim(prm.read_text().splitlines()) + ["```", ""]
    out += ["## The plain program", ""]
    out.append(
        f"The program is `examples/{name}/{name}.cc`; "
        f"build it with the project (`cmake --build build --target {name}`) and "
        f"run it as `cd build/examples/{name} && ./{name}` "
        f"(or `mpirun -np 2 ./{name}`)."
    )
    out.append("")
    return "\n".join(collapse_blank_lines(out))


def step_number(path):
    match = re.match(r"step-(\d+)$", path.name)
    return int(match.group(1)) if match else None


def index(step_dirs):
    out = ["# The tutorial steps", ""]
    out.append(
        "Literate programs on the hfpd library, in the style of deal.II's "
        "tutorial: read them in order. Each page is rendered from "
        "`examples/step-N/step-N.cc` by `scripts/render_steps.py`; "
        "`doc/tutorial.md` says what each one teaches."
    )
    out.append("")
    for step_dir in step_dirs:
        name = step_dir.name
        out.append(f"- [{name}]({name}.md): {title_and_body(step_dir)[0]}")
    out.append("")
    return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--check", action="store_true", help="fail if a rendered page is out of date"
    )
    args = parser.parse_args()
    step_dirs = sorted(
        (p for p in (ROOT / "examples").glob("step-*") if step_number(p) is not None
         and (p / f"{p.name}.cc").exists()),
        key=step_number,
    )
    pages = {ROOT / "doc" / "steps" / f"{p.name}.md": render(p) for p in step_dirs}
    pages[ROOT / "doc" / "steps" / "README.md"] = index(step_dirs)
    stale = [path for path, text in pages.items()
             if not path.exists() or path.read_text() != text]
    if args.check:
        for path in stale:
            print(f"out of date: {path.relative_to(ROOT)}")
        return 1 if stale else 0
    (ROOT / "doc" / "steps").mkdir(parents=True, exist_ok=True)
    for path, text in pages.items():
        path.write_text(text)
    print(f"wrote {len(pages)} pages to doc/steps/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
