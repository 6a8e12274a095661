# tests for src/linalg
