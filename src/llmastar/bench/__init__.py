"""Benchmark suites: many (map, query, planner) runs written to results files, tables and figures."""
