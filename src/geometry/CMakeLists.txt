# src/geometry
