## tests/render/local.mk - the renderer's tests.
