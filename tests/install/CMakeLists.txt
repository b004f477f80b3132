# tests/install: filled by its issue
