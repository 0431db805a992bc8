# The linters of `make lint`, at the versions tools/dev-requirements.txt pins (a test,
# tests/python/test_product.py, checks the two agree). `pip install pre-commit && pre-commit
# install`; `pre-commit run --all-files` is `make lint`.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: ruff check
        language: python
        additional_dependencies: ["ruff==0.17.7"]
        types_or: [python, pyi]
        exclude: ^python/gtsom_nav/_core\.pyi$
      - id: ruff-format
        name: ruff format --check
        entry: ruff format --check
        language: python
        additional_dependencies: ["ruff==0.17.7"]
        types_or: [python, pyi]
        exclude: ^python/gtsom_nav/_core\.pyi$
      - id: clang-format
        name: clang-format --dry-run --Werror
        entry: clang-format --dry-run --Werror
        language: python
        additional_dependencies: ["clang-format==23.1.5"]
        files: \.(cpp|hpp)$
