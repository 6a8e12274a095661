# tests for src/mesh
