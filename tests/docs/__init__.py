"""The README and the guides: what they say secrun does, it does."""
