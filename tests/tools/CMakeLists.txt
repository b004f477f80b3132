# tests/tools: filled by its issue
