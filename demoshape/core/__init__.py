"""The domain: plain Python and numpy (numba for the hot loops, scipy for statistics). No web, no database."""
