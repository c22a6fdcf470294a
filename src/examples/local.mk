## src/examples/local.mk
