"""Datasets in the formats of other tools (Parquet, Minari, ...), written from and read into storage."""
