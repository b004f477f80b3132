# tests/bench: filled by its issue
