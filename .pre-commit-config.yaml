# ruff (lint) and ruff format before each commit: `pip install pre-commit && pre-commit install`.
# The same checks run in `make lint` (and so in `make test` and CI); the version is the lock's.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff
        args: [--fix]
        files: ^(src|tests|benchmarks|tools|book/_ext)/
      - id: ruff-format
        files: ^(src|tests|benchmarks|tools|book/_ext)/
