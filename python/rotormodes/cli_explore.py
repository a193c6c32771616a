"""``rotormodes explore FILE.toml [--port N] [--no-browser] [--hub HUB.toml]
[--blades N]``: the interactive design explorer (docs/explore.md) on a
local web page."""

from __future__ import annotations

import socket


def add_parser(sub) -> None:
    """Registers the ``explore`` subcommand."""
    x = sub.add_parser(
        "explore",
        help="interactive design explorer in the browser",
        description="A local web page with a slider for every design parameter (the "
        "retention's, the operating collective and coning, the rotor speed) and the Campbell "
        "diagram, damping, mode table, achieved delta3/alpha2, divergence speed and (with "
        "--hub) the ground-resonance margin, updated on every change; 'Save' writes the "
        "design as TOML (docs/explore.md).",
    )
    x.add_argument("file", metavar="FILE", help="input file (TOML)")
    x.add_argument("--port", type=int, default=0, help="port to serve on (default: a free one)")
    x.add_argument(
        "--no-browser", action="store_true", help="do not open a browser; print the address"
    )
    x.add_argument("--hub", metavar="HUB.toml", help="TOML file with a [hub] table")
    x.add_argument(
        "--blades",
        type=int,
        help="blade count (default: the file's [aerodynamics] blades, else 4)",
    )


def free_port() -> int:
    """A port no one listens on now."""
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def run(args, error) -> None:
    """Serves the explorer until interrupted; ``error`` is the CLI's error type."""
    from .explore import serve

    if args.port < 0 or args.port > 65535:
        raise error(f"invalid value for `--port`: {args.port} (0 to 65535)")
    if args.blades is not None and args.blades < 1:
        raise error(f"invalid value for `--blades`: {args.blades} (at least 1)")
    serve(
        args.file,
        port=args.port or free_port(),
        open_browser=not args.no_browser,
        hub=args.hub,
        blades=args.blades,
    )
