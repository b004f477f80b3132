# evaluator: filled by its issue
