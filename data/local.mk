## data/local.mk - example surfaces and application data.
