"""Command line of the derivation: ``python -m derive {summary,generate,audit,check}``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m derive", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("summary", help="print the derived equations of motion")
    gen = sub.add_parser("generate", help="render generated/ (and clear numba caches)")
    gen.add_argument("--out", type=Path, default=None, help="target directory (default generated/)")
    audit = sub.add_parser(
        "audit", help="compare the paper's printed equations with the derivation"
    )
    audit.add_argument("--json", action="store_true", help="print the verdicts as JSON")
    audit.add_argument("--markdown", type=Path, default=None, help="write the report to this file")
    sub.add_parser(
        "check",
        help="exit 1 with a unified diff when generated/ or docs/audit.md "
        "no longer match the symbolic model",
    )
    args = parser.parse_args(argv)

    if args.command == "summary":
        from .summary import summary_text

        print(summary_text())
    elif args.command == "check":
        import difflib

        from .audit import audit_markdown, run_audit
        from .codegen import GENERATED, ROOT, stale_diff

        diff = stale_diff(GENERATED)
        audit = ROOT / "docs" / "audit.md"
        diff += "".join(
            difflib.unified_diff(
                audit.read_text().splitlines(keepends=True),
                audit_markdown(run_audit()).splitlines(keepends=True),
                "docs/audit.md (committed)",
                "docs/audit.md (rendered now)",
            )
        )
        if diff:
            print(diff, end="")
            print("stale: run `make derive` to regenerate on purpose", file=sys.stderr)
            return 1
        print("generated/ and docs/audit.md match the symbolic model")
    elif args.command == "generate":
        from .codegen import GENERATED, write_all

        for path in write_all(args.out or GENERATED):
            print(f"wrote {path}")
    else:
        from .audit import audit_json, audit_markdown, run_audit

        results = run_audit()
        if args.markdown:
            args.markdown.write_text(audit_markdown(results))
        if args.json:
            print(audit_json(results))
        elif not args.markdown:
            print(audit_markdown(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
