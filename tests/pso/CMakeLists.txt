# tests/pso: filled by its issue
