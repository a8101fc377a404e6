# Google Benchmark drivers; filled by the narrow-phase work.
