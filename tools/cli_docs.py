#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Build-time generators of the installed documentation (cmake/AerolpvCliDocs.cmake,
cmake/AerolpvPackaging.cmake):

  cli_docs.py cli --cli BUILD/aerolpv --version X.Y.Z --out DIR [--help2man PATH]
      reads `aerolpv --help` and `aerolpv <subcommand> --help` (CLI11's format)
      and writes DIR/man1/aerolpv.1.gz and aerolpv-<subcommand>.1.gz (help2man,
      when given) and DIR/completion/aerolpv (a bash completion function),
      then DIR/stamp. DIR/man1 and DIR/completion are rebuilt from scratch.
  cli_docs.py gzip SRC DEST [SRC DEST ...]
      compresses each SRC to DEST like `gzip -9n` (best compression, no file
      name, time stamp 0), as Debian wants for /usr/share/doc and man pages.

The help text is the only input: a flag added to the CLI appears in the man
page and the completion at the next build. Any failure exits non-zero with
one line naming what failed.
"""
import argparse
import gzip
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

PROGRAM = "aerolpv"


def gzip_n(src, dest):
    """gzip -9n: level 9, no name and mtime 0 in the header (reproducible)."""
    data = Path(src).read_bytes()
    dest = Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    with open(dest, "wb") as raw:
        with gzip.GzipFile(filename="", mode="wb", compresslevel=9, fileobj=raw, mtime=0) as gz:
            gz.write(data)


def help_text(cli, args):
    """`aerolpv ARGS --help`, run as `aerolpv` (argv[0]) so that the usage line
    names the program, not the build path."""
    out = subprocess.run([PROGRAM, *args, "--help"], executable=str(cli), capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"'{PROGRAM} {' '.join([*args, '--help'])}' exited {out.returncode}: {out.stderr.strip()}")
    return out.stdout


SECTION = re.compile(r"^(\S[^:]*):\s*$")  # "Options:", "Subcommands:", "Trim point:" ...
ENTRY = re.compile(r"^  (\S+)(.*)$")  # an option or subcommand line (two spaces)
NUMERIC_TYPES = {"FLOAT", "INT", "UINT", "NUMBER", "FLOAT ...", "INT ..."}


def parse_subcommands(text):
    """[(name, one-line description)] of the 'Subcommands:' section."""
    subs, in_section = [], False
    for line in text.splitlines():
        m = SECTION.match(line)
        if m:
            in_section = m.group(1) == "Subcommands"
            continue
        if in_section:
            e = ENTRY.match(line)
            if e:
                subs.append((e.group(1), e.group(2).strip()))
    if not subs:
        raise RuntimeError(f"no 'Subcommands:' section in '{PROGRAM} --help'")
    return subs


def parse_options(text):
    """{flag: value kind} of every option line: None for a switch, 'number',
    'text' (completed as a file name) or a list of choices ({a,b,c})."""
    options = {}
    for line in text.splitlines():
        e = ENTRY.match(line)
        if not e or not e.group(1).startswith("-"):
            continue
        names = [n for n in e.group(1).split(",") if n.startswith("-")]
        # The type column: what follows the names up to the description (two spaces).
        rest = e.group(2)
        kind_text = re.split(r"\s{2,}", rest.strip(), maxsplit=1)[0] if rest.startswith(" ") and not rest.startswith("  ") else ""
        choices = re.search(r"\{([^{}]*)\}", kind_text)
        if choices:
            kind = [c.strip() for c in choices.group(1).split(",") if c.strip()]
        elif re.match(r"(\[)?(FLOAT|INT|UINT|NUMBER)\b", kind_text):
            kind = "number"
        elif re.match(r"(\[)?[A-Z][A-Z_:]*\b", kind_text):
            kind = "text"
        else:
            kind = None
        for n in names:
            options[n] = kind
    if "--help" not in options:
        raise RuntimeError("no --help option in a help text: not CLI11's format?")
    return options


def bash_word_list(words):
    return " ".join(words)


def completion_script(subcommands, main_options, sub_options):
    sub_names = [name for name, _ in subcommands]
    lines = [
        "# bash completion for aerolpv(1)                           -*- shell-script -*-",
        "# SPDX-License-Identifier: Apache-2.0",
        "# Generated at build time by tools/cli_docs.py from `aerolpv --help` and each",
        "# subcommand's --help: do not edit.",
        "",
        "_aerolpv()",
        "{",
        "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}",
        "    local sub='' i",
        "    for ((i = 1; i < COMP_CWORD; i++)); do",
        "        case ${COMP_WORDS[i]} in",
        f"            {'|'.join(sub_names)})",
        "                sub=${COMP_WORDS[i]}",
        "                break",
        "                ;;",
        "        esac",
        "    done",
        "",
        "    # The value of the option just typed: one of its choices, nothing for a",
        "    # number, a file name otherwise.",
        '    case "$sub $prev" in',
    ]
    by_kind = {}
    for sub, options in [("", main_options)] + [(s, sub_options[s]) for s in sub_names]:
        for flag, kind in sorted(options.items()):
            if kind is None:
                continue
            key = ("choices", tuple(kind)) if isinstance(kind, list) else (kind,)
            by_kind.setdefault(key, []).append(f'"{sub} {flag}"')
    for key in sorted(by_kind, key=str):
        patterns = "|".join(by_kind[key])
        lines.append(f"        {patterns})")
        if key[0] == "choices":
            lines.append(f"            mapfile -t COMPREPLY < <(compgen -W '{bash_word_list(key[1])}' -- \"$cur\")")
        elif key[0] == "number":
            lines.append("            COMPREPLY=()")
        else:
            lines.append("            compopt -o filenames 2>/dev/null")
            lines.append("            mapfile -t COMPREPLY < <(compgen -f -- \"$cur\")")
        lines.append("            return")
        lines.append("            ;;")
    lines += [
        "    esac",
        "",
        "    local words",
        '    case "$sub" in',
        "        '')",
        f"            words='{bash_word_list(sorted(main_options))}'",
        '            [[ $cur == -* ]] || words="$words ' + bash_word_list(sub_names) + '"',
        "            ;;",
    ]
    for s in sub_names:
        lines += [f"        {s})", f"            words='{bash_word_list(sorted(sub_options[s]))}'", "            ;;"]
    lines += [
        "    esac",
        '    mapfile -t COMPREPLY < <(compgen -W "$words" -- "$cur")',
        "} &&",
        "    complete -F _aerolpv aerolpv",
        "",
        "# ex: filetype=sh",
        "",
    ]
    return "\n".join(lines)


def write_wrapper(directory, name, cli, args):
    """An executable `name` that runs the CLI with ARGS first and argv[0]
    'aerolpv': what help2man reads --help from."""
    path = Path(directory) / name
    quoted = " ".join(f"'{a}'" for a in args)
    path.write_text(f'#!/bin/bash\nexec -a {PROGRAM} \'{cli}\' {quoted} "$@"\n')
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return path


def man_page(help2man, wrapper, version, name_line, include, out):
    """help2man on the wrapper, written uncompressed to `out`. help2man takes
    the program name from the version string ("aerolpv X.Y.Z"); a
    subcommand's page is then renamed to the wrapper's name (aerolpv-trim)
    in its title (.TH) and NAME line, so that `man aerolpv-trim` and whatis
    find it."""
    cmd = [str(help2man), "--no-info", "--no-discard-stderr", f"--version-string={version}",
           f"--name={name_line}", "--section=1", f"--include={include}", f"--output={out}", str(wrapper)]
    done = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ, "LC_ALL": "C.UTF-8"})
    if done.returncode != 0:
        raise RuntimeError(f"help2man failed for {wrapper.name}: {done.stderr.strip()}")
    if wrapper.name != PROGRAM:
        text = Path(out).read_text()
        title = f".TH {wrapper.name.upper()} "
        name = wrapper.name.replace("-", "\\-") + " \\- "
        text, n_title = re.subn(r"^\.TH AEROLPV ", lambda m: title, text, count=1, flags=re.MULTILINE)
        text, n_name = re.subn(r"^aerolpv \\- ", lambda m: name, text, count=1, flags=re.MULTILINE)
        if n_title != 1 or n_name != 1:
            raise RuntimeError(f"help2man's page for {wrapper.name} has no .TH or NAME line to rename")
        Path(out).write_text(text)


def man_include(see_also, version):
    return (
        "[SEE ALSO]\n" + ",\n".join(f".BR {p} (1)" for p in see_also) + "\n"
        ".PP\nThe documentation in /usr/share/doc/aerolpv and in the project's docs/ directory.\n"
        "[COPYRIGHT]\nCopyright 2026 aerolpv developers.\n"
        "Licensed under the Apache License, Version 2.0 (/usr/share/doc/aerolpv/copyright).\n"
        "[REPORTING BUGS]\naerolpv developers <aerolpv@lists.aerolpv.org>\n")


def strip_description(text):
    return text.rstrip(".").replace("\\", "\\\\")


def cli_docs(args):
    cli = Path(args.cli).resolve()
    out = Path(args.out)
    main_help = help_text(cli, [])
    subcommands = parse_subcommands(main_help)
    main_options = parse_options(main_help)
    sub_options = {s: parse_options(help_text(cli, [s])) for s, _ in subcommands}

    for d in ("man1", "completion"):
        shutil.rmtree(out / d, ignore_errors=True)
        (out / d).mkdir(parents=True)
    (out / "completion" / PROGRAM).write_text(completion_script(subcommands, main_options, sub_options))

    if args.help2man:
        with tempfile.TemporaryDirectory(prefix="aerolpv_cli_docs_") as tmp:
            pages = [(PROGRAM, [], "longitudinal flight dynamics and quasi-LPV models of the Boeing 747",
                      [f"{PROGRAM}-{s}" for s, _ in subcommands])]
            pages += [(f"{PROGRAM}-{s}", [s], strip_description(desc) or f"the {s} subcommand of aerolpv",
                       [PROGRAM]) for s, desc in subcommands]
            for name, sub_args, name_line, see_also in pages:
                wrapper = write_wrapper(tmp, name, cli, sub_args)
                include = Path(tmp) / f"{name}.h2m"
                include.write_text(man_include(see_also, args.version))
                page = Path(tmp) / f"{name}.1"
                man_page(args.help2man, wrapper, f"{PROGRAM} {args.version}", name_line, include, page)
                gzip_n(page, out / "man1" / f"{name}.1.gz")
    (out / "stamp").write_text("".join(f"{s}\n" for s, _ in subcommands))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    c = commands.add_parser("cli", help="man pages and bash completion from the CLI's --help")
    c.add_argument("--cli", required=True, help="the built aerolpv program")
    c.add_argument("--version", required=True, help="the project version (for the man pages)")
    c.add_argument("--out", required=True, help="output directory")
    c.add_argument("--help2man", help="help2man program (no man pages without it)")
    g = commands.add_parser("gzip", help="gzip -9n SRC to DEST, for each pair")
    g.add_argument("files", nargs="+", help="SRC DEST [SRC DEST ...]")
    args = parser.parse_args()
    try:
        if args.command == "cli":
            cli_docs(args)
        else:
            if len(args.files) % 2:
                raise RuntimeError("gzip needs SRC DEST pairs")
            for src, dest in zip(args.files[::2], args.files[1::2]):
                gzip_n(src, dest)
    except (OSError, RuntimeError) as e:
        print(f"cli_docs: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
