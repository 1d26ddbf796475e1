"""The robodyn web server: viser, one Session per browser tab (or one shared session).

Binds loopback unless told otherwise.  If the port is taken the next free
one is used and the URL printed says which.  A session that fails to build
leaves a notification in its tab; the server and the other tabs go on.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass, field
from typing import Any

import viser

from app.robot import Robot
from app.robots import load_robot
from app.ui.session import Session

log = logging.getLogger("robodyn")


@dataclass
class App:
    """A running robodyn server: its viser server, sessions by client id, and the default robot."""

    server: viser.ViserServer
    robot: Robot
    shared: bool = False
    sessions: dict[int, Session] = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)

    @property
    def url(self) -> str:
        host = self.server.get_host()
        shown = "127.0.0.1" if host in ("0.0.0.0", "") else host
        return f"http://{shown}:{self.server.get_port()}"

    def connect(self, client: viser.ClientHandle) -> None:
        """Build this tab's session; a failure is shown in the tab and logged."""
        try:
            session = Session(client, self.robot)
        except Exception as exc:  # noqa: BLE001 - one tab's failure must not stop the server
            log.exception("session for client %s failed to start", client.client_id)
            client.add_notification("robodyn could not start this session", f"{type(exc).__name__}: {exc}", color="red")
            return
        with self.lock:
            self.sessions[client.client_id] = session

    def disconnect(self, client: viser.ClientHandle) -> None:
        """Free the session of a closed tab."""
        with self.lock:
            session = self.sessions.pop(client.client_id, None)
        if session is not None:
            session.close()

    def stop(self) -> None:
        with self.lock:
            sessions, self.sessions = list(self.sessions.values()), {}
        for session in sessions:
            session.close()
        self.server.stop()


def start_app(robot_name: str = "NS", host: str = "127.0.0.1", port: int = 8080, shared: bool = False, verbose: bool = False) -> App:
    """Start the server in this process (threads) and return its handle; stop with ``app.stop()``."""
    robot = load_robot(robot_name)
    server = viser.ViserServer(host=host, port=port, label="robodyn", verbose=verbose)
    app = App(server=server, robot=robot, shared=shared)
    if shared:
        app.sessions[-1] = Session(server, robot)
    else:
        server.on_client_connect(app.connect)
        server.on_client_disconnect(app.disconnect)
    return app


def serve(robot_name: str = "NS", host: str = "127.0.0.1", port: int = 8080, shared: bool = False) -> int:
    """``robodyn serve``: run until interrupted; print the URL (and the port actually used)."""
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    app = start_app(robot_name, host=host, port=port, shared=shared, verbose=False)
    used = app.server.get_port()
    if used != port:
        print(f"robodyn: port {port} is taken; using {used}", flush=True)
    print(f"robodyn: serving {app.robot.name} at {app.url}  ({'shared session' if shared else 'one session per tab'}; Ctrl-C stops)", flush=True)
    if host not in ("127.0.0.1", "localhost", "::1"):
        print(f"robodyn: listening on {host}: other machines can connect (classroom mode)", flush=True)
    try:
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        app.stop()
    return 0


def session_of(app: App, client_id: int) -> Any:
    """The session of a client id (tests and screenshots inspect it)."""
    with app.lock:
        return app.sessions.get(client_id)
