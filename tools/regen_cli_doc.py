#!/usr/bin/env python3
"""Rewrite the help blocks of docs/cli.md from the built executable.

Usage: tools/regen_cli_doc.py [path/to/srpgnc]   (default build/bin/srpgnc)

Each block sits between `<!-- help: COMMAND -->` and `<!-- /help -->`; ctest's
Cli.DocsMatchTheHelpText fails when a block differs from `srpgnc COMMAND --help`.
"""
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
exe = sys.argv[1] if len(sys.argv) > 1 else str(root / "build/bin/srpgnc")
doc = root / "docs/cli.md"
text = doc.read_text()


def block(match):
    command = match.group(1)
    args = [exe] + ([] if command == "srpgnc" else [command]) + ["--help"]
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    return f"<!-- help: {command} -->\n```text\n{out}```\n<!-- /help -->"


new = re.sub(r"<!-- help: (\S+) -->.*?<!-- /help -->", block, text, flags=re.S)
doc.write_text(new)
print(f"{doc}: {'rewritten' if new != text else 'unchanged'}")
