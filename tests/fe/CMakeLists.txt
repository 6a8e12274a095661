# tests for src/fe
