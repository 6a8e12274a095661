# tests for src/assembly
