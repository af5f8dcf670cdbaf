"""A load bot reads the server's frames through demoshape.protocol and plays the demonstrator itself: fed the
frames of a real game that its own flaps drive, it flaps exactly when the demonstrator with its seed decides to."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from demoshape import protocol
from demoshape.core.demonstrator import Demonstrator, View, view_of
from demoshape.core.flappy import Game, Physics
from demoshape.tools.loadbots import Bot, Tally


class Wire:
    """Stands in for the raw socket: keeps what the bot sends."""

    def __init__(self) -> None:
        self.sent: list[bytes] = []

    def send_frame(self, data: bytes) -> None:
        self.sent.append(data)

    def text(self, i: int) -> str:
        """The payload of the i-th frame sent (a short masked client frame: 2 bytes, the mask, the payload)."""
        data = self.sent[i]
        mask, payload = data[2:6], data[6:]
        return bytes(b ^ mask[j % 4] for j, b in enumerate(payload)).decode()


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**63 - 1), st.integers(0, 2**40), st.sampled_from([30.0, 60.0]))
def test_the_load_bot_flaps_when_the_demonstrator_would(game_seed: int, bot_seed: int, tick_rate: float) -> None:
    physics = Physics(tick_rate=tick_rate)
    bot = Bot("ws://unused", Tally(), bot_seed, deadline=1e18, steady=1e18)
    wire = Wire()
    bot.sock = wire  # type: ignore[assignment]  # a stand-in socket that records what the bot sends
    bot.on_text(protocol.hello_frame("s", "p", tick_rate, physics.to_dict(), [], 1024, 60).encode())
    game = Game(game_seed, physics)
    bot.on_text(protocol.game_frame("g", game_seed, physics.to_dict(), tick_rate, [], 0, 0.0, 100.0, 0.0).encode())
    reference = Demonstrator(bot_seed, physics=physics)
    flap = False
    flaps = 0
    while not game.over and game.state.t < 3000:
        res = game.tick(flap)
        s = res.state
        before = len(wire.sent)
        bot.on_text(
            protocol.state_frame(
                s.t, s.x, s.y, s.v, game.tube, game.course.window_middle(game.tube), flap, over=res.game_over
            ).encode()
        )
        flap = len(wire.sent) > before
        if flap:  # stamped with the tick of the state it answers
            assert wire.text(-1) == protocol.flap(s.t)
        if not res.game_over:
            assert flap == reference.decide(view_of(game)), f"tick {s.t}"
        else:
            assert not flap  # no flap after the last state
        flaps += flap
    assert bot.ticks == game.state.t
    assert flaps == len(wire.sent)


def test_view_of_a_state_frame_is_the_games_view() -> None:
    """What the bot builds from ``y, v, m, k`` is what the demonstrator sees in-process."""
    game = Game(3)
    for _ in range(50):
        game.tick(game.state.t % 9 == 0)
    s = game.state
    msg = protocol.parse(
        protocol.state_frame(s.t, s.x, s.y, s.v, game.tube, game.course.window_middle(game.tube), False)
    )
    assert View(y=msg["y"], v=msg["v"], window_middle=msg["m"], tube=msg["k"]) == view_of(game)
