# luz_reference: the scalar double-precision reference renderer (the oracle).
# It shares the Scene description with the host and nothing else.
