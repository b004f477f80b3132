# libcdb: filled by its issue
