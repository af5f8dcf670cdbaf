# The gate of scripts/test, before each commit. Local hooks on the repository's .venv (scripts/setup ".[test]"
# makes it), so nothing is downloaded: `.venv/bin/pre-commit install` once, then `git commit` runs them;
# `.venv/bin/pre-commit run --all-files` runs them on the whole tree.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check --force-exclude
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format --check
        entry: .venv/bin/ruff format --check --force-exclude
        language: system
        types: [python]
      - id: typecheck
        name: mypy (scripts/typecheck)
        entry: scripts/typecheck
        language: system
        types: [python]
        pass_filenames: false
