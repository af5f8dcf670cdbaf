"""demoshape: human demonstrations in Flappy Bird shaping Q-learning in a grid maze.

The layers, lowest first (``docs/architecture.md``; ``tests/test_architecture.py`` enforces them):

- ``demoshape.core``: the domain (physics, agent space, visit counting, L, maze, Q-learning, experiments);
- ``demoshape.storage``: SQLAlchemy models, migrations, data functions (the repository's ``storage/``);
- ``demoshape.presentation``: Plotly figures and the offline report;
- ``demoshape.protocol``: the play protocol's frames, shared by the server and its clients;
- ``demoshape.server``: the FastAPI app, the play socket, jobs (the repository's ``server/``);
- ``demoshape.tools``: clients and measurements (bots, bench, soak, verify); the app never imports them;
- ``demoshape.cli``: the ``demoshape`` command, which wires them all.
"""
