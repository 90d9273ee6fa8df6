# Google Benchmark programs are declared with advat_bench() in the plugin folders they measure.
