## tests/bench/local.mk - benchmarks, built and run by `make bench`.

# Evaluation speed, plain vs prepared (owner: eval).
bench_programs += tests/bench/bench-eval
EXTRA_PROGRAMS += tests/bench/bench-eval
tests_bench_bench_eval_SOURCES = tests/bench/bench-eval.c
tests_bench_bench_eval_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_bench_bench_eval_LDADD = $(TESTS_CORE_LIBS)
