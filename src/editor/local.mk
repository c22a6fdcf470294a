## src/editor/local.mk
