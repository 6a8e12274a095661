# src/linalg
