"""Child process of the Equations tab: ``python -m app.ui.derive_worker ROBOT_FILE JOINTS PARAMETERS``.

Writes one JSON object per line on stdout: {"progress": f, "message": m}
while deriving, then {"done": {summary, mathml, latex, python, c}} or
{"error": text}.  The parent terminates the process to cancel.
"""

from __future__ import annotations

import json
import sys


def main(argv: list[str]) -> int:
    path, joints, parameters = argv[0], int(argv[1]), argv[2]

    def emit(record: dict) -> None:
        sys.stdout.write(json.dumps(record) + "\n")
        sys.stdout.flush()

    try:
        from app.robots import load_robot
        from app.symbolic import derive
        from app.symbolic.cli import summary

        d = derive(load_robot(path), joints, parameters, progress=lambda f, m: emit({"progress": float(f), "message": str(m)}))
        emit({"done": {"summary": summary(d), "mathml": d.mathml(), "latex": d.latex(), "python": d.python_source(), "c": d.c_source()}})
    except Exception as exc:  # noqa: BLE001 - reported to the parent as one line
        emit({"error": f"{type(exc).__name__}: {exc}"})
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
