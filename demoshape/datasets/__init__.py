"""Dataset formats of the demonstrations (Minari, npz, JSON Lines): export, and import that replays first."""
