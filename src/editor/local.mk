include src/editor/model/local.mk
## src/editor/local.mk
