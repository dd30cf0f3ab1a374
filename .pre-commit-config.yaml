# pip install pre-commit && pre-commit install: these run on the files of every commit
# (`pre-commit run --all-files`: on the whole tree). The hooks are PyPI packages (repo: local,
# language: python), so they install where only the package registries are reachable; ruff's
# version is the one the test extra pins, its rules are pyproject.toml's [tool.ruff].
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: ruff check --force-exclude
        language: python
        additional_dependencies: ["ruff==0.17.7"]
        types_or: [python, pyi]
        require_serial: true
      - id: trailing-whitespace
        name: trailing whitespace
        entry: trailing-whitespace-fixer
        language: python
        additional_dependencies: ["pre-commit-hooks==6.0.0"]
        types: [text]
        # files that programs write (metrics.csv, JSON reports) are kept as written
        exclude: ^(pretrained|docs/results)/
      - id: end-of-file-fixer
        name: end of file
        entry: end-of-file-fixer
        language: python
        additional_dependencies: ["pre-commit-hooks==6.0.0"]
        types: [text]
        exclude: ^(pretrained|docs/results)/
      - id: check-yaml
        name: YAML parses
        entry: check-yaml
        language: python
        additional_dependencies: ["pre-commit-hooks==6.0.0"]
        types: [yaml]
