# tests/eval: filled by its issue
