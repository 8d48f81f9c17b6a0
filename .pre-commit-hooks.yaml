# pre-commit hooks that other repositories can use to lint their secrun action and scene files:
#   repos:
#     - repo: https://github.com/<owner>/secrun
#       rev: v0.1.0
#       hooks:
#         - id: secrun-lint
- id: secrun-lint
  name: secrun lint
  description: Check secrun action files (YAML, schema, the semantic lint of their SECs), their scenes and tasks.
  entry: secrun lint
  language: python
  files: ^actions/.*\.ya?ml$
  # Scenes (actions/scenes/) are linted as scenes, against their action; tasks (actions/tasks/) as tasks.
  types: [yaml]
