# src/assembly
