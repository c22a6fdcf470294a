## src/tools/local.mk
