# tests/cdb: filled by its issue
