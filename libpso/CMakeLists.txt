# libpso: filled by its issue
