"""secrun.spec: file models, loading, lint, schemas, the fixtures of bad input under tests/data/."""
