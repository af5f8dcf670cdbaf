"""The shipped maze layouts (``*.txt``, one per name in :data:`demoshape.core.maze.SHIPPED`)."""
