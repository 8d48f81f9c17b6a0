# pre-commit hooks that other repositories can use to lint their secrun action files:
#   repos:
#     - repo: https://github.com/<owner>/secrun
#       rev: v0.1.0
#       hooks:
#         - id: secrun-lint
- id: secrun-lint
  name: secrun lint
  description: Check secrun action files (YAML, schema and the semantic lint of their SECs).
  entry: secrun lint
  language: python
  files: ^actions/.*\.ya?ml$
  # Scenes and tasks are other file kinds with their own models.
  exclude: ^actions/(scenes|tasks)/
  types: [yaml]
