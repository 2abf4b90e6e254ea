# pre-commit install  -> ruff (lint + format) and `make check` before every commit
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/python -m ruff check --fix
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: .venv/bin/python -m ruff format
        language: system
        types: [python]
      - id: derive-check
        name: generated/ and docs/audit.md match the symbolic model
        entry: make check
        language: system
        pass_filenames: false
        files: ^(derive/|templates/|generated/|docs/audit\.md)
