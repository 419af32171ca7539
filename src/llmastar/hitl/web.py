"""The browser front end: a FastAPI app serving one static page and a small JSON API over sessions.

Each session is isolated; uploads are size-limited and written under a server-made temporary folder
with a server-chosen name (the client's file name only lends its extension); errors are JSON messages.
"""

from __future__ import annotations

import io
import secrets
import tempfile
import threading
from importlib import resources
from pathlib import Path
from typing import Any

from fastapi import FastAPI, File, Form, HTTPException, Request, UploadFile
from fastapi.responses import HTMLResponse, JSONResponse, Response

from llmastar.errors import LlmastarError
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.grid.core import parse_cell
from llmastar.grid.text import format_text
from llmastar.grid.load import load_map
from llmastar.hitl.decisions import parse_decision
from llmastar.hitl.session import MODES, Session, SessionSettings
from llmastar.llm.spec import LlmSettings, check_settings
from llmastar.registry import REGISTRY
from llmastar.search.problem import Problem

MAX_UPLOAD_BYTES = 4 * 1024 * 1024
MAX_SESSIONS = 16
MAX_SIDE = 256
UPLOAD_SUFFIXES = (".txt", ".map", ".yaml", ".yml", ".pgm", ".png", ".bmp")
STEERABLE = tuple(name for name, entry in REGISTRY.items() if entry.steerable)
ADVISORS = ("llm", "oracle", "person")


class BadRequest(Exception):
    """A request the person can fix; its message is shown on the page."""


async def _save_upload(upload: UploadFile, folder: Path, stem: str) -> Path:
    suffix = Path(upload.filename or "").suffix.lower()
    if suffix not in UPLOAD_SUFFIXES:
        raise BadRequest(f"a map file must end in {', '.join(UPLOAD_SUFFIXES)}, not '{suffix or 'nothing'}'.")
    data = await upload.read(MAX_UPLOAD_BYTES + 1)
    if len(data) > MAX_UPLOAD_BYTES:
        raise BadRequest(f"the upload is larger than {MAX_UPLOAD_BYTES // (1024 * 1024)} MiB.")
    path = folder / f"{stem}{suffix}"
    path.write_bytes(data)
    return path


def create_app() -> FastAPI:
    app = FastAPI(title="llmastar", docs_url=None, redoc_url=None)
    sessions: dict[str, Session] = {}
    lock = threading.Lock()
    uploads = tempfile.TemporaryDirectory(prefix="llmastar-uploads-")
    app.state.uploads = uploads

    @app.exception_handler(BadRequest)
    async def bad_request(_: Request, error: BadRequest) -> JSONResponse:
        return JSONResponse({"error": str(error)}, status_code=400)

    @app.exception_handler(LlmastarError)
    async def domain_error(_: Request, error: LlmastarError) -> JSONResponse:
        return JSONResponse({"error": str(error)}, status_code=400)

    @app.exception_handler(Exception)
    async def unexpected(_: Request, error: Exception) -> JSONResponse:
        return JSONResponse({"error": f"the server could not do that ({type(error).__name__}: {error})."},
                            status_code=500)

    def get(session_id: str) -> Session:
        with lock:
            session = sessions.get(session_id)
        if session is None:
            raise HTTPException(404, "no such session")
        return session

    @app.get("/", response_class=HTMLResponse)
    def page() -> str:
        return resources.files("llmastar.hitl").joinpath("static/index.html").read_text(encoding="utf-8")

    @app.get("/api/maps")
    def maps() -> list[dict[str, Any]]:
        return [{"name": name, "start": list(m.start), "goal": list(m.goal)} for name, m in PAPER_MAPS.items()]

    @app.get("/api/planners")
    def planners() -> list[dict[str, str]]:
        return [{"name": name, "help": REGISTRY[name].help} for name in STEERABLE]

    @app.post("/api/sessions")
    async def create(map_name: str = Form(""), start: str = Form(""), goal: str = Form(""),
                     planner: str = Form("llm-astar"),
                     advisor: str = Form("llm"), llm: str = Form("embedded"), mode: str = Form("approve-each"),
                     adaptive_value: bool = Form(True), max_stages: int = Form(8),
                     file: UploadFile | None = File(None), image: UploadFile | None = File(None)) -> dict[str, Any]:
        if mode not in MODES:
            raise BadRequest(f"mode must be one of {', '.join(MODES)}.")
        if planner not in STEERABLE:
            raise BadRequest(f"the page steers {', '.join(STEERABLE)}, not '{planner}'.")
        if advisor not in ADVISORS:
            raise BadRequest(f"advisor must be one of {', '.join(ADVISORS)}.")
        if not 1 <= max_stages <= 32:
            raise BadRequest("max stages must be between 1 and 32.")
        settings = LlmSettings(spec=llm or "embedded")
        check_settings(settings)
        with lock:
            if sum(not s.done for s in sessions.values()) >= MAX_SESSIONS:
                raise BadRequest(f"{MAX_SESSIONS} sessions are running; finish or stop one first.")
        session_id = secrets.token_urlsafe(12)
        if file is not None and file.filename:
            folder = Path(uploads.name) / session_id
            folder.mkdir()
            if image is not None and image.filename:
                await _save_upload(image, folder, "map-image")
            path = await _save_upload(file, folder, "map")
            if path.suffix in (".yaml", ".yml"):
                _point_yaml_at_upload(path, folder)
            name = Path(file.filename).name[:60]
            try:
                spec = load_map(str(path))
            except LlmastarError as error:  # name the person's file, not the server's folder
                raise BadRequest(str(error).replace(str(path), name).replace(str(folder), "upload")) from None
        elif map_name:
            spec = load_map(map_name)
            name = map_name
        else:
            raise BadRequest("pick a built-in map or upload a map file.")
        grid = spec.grid
        if grid.height > MAX_SIDE or grid.width > MAX_SIDE:
            raise BadRequest(f"the page plans on maps up to {MAX_SIDE}x{MAX_SIDE}; this one is "
                             f"{grid.height}x{grid.width}.")
        start_cell = parse_cell(start, "start") if start else spec.start
        goal_cell = parse_cell(goal, "goal") if goal else spec.goal
        if start_cell is None or goal_cell is None:
            raise BadRequest("click the map to place the start and the goal.")
        problem = Problem(grid, start_cell, goal_cell)
        invalid = problem.invalid_status()
        if invalid is not None:
            raise BadRequest(f"cannot plan: {invalid.value.replace('_', ' ')}.")
        session = Session(problem, name, SessionSettings(planner=planner, advisor=advisor, llm=settings,
                                                         mode=mode,  # type: ignore[arg-type]
                                                         max_stages=max_stages, adaptive_value=adaptive_value))
        with lock:
            sessions[session_id] = session
        session.start()
        return {"id": session_id, "map": name, "rows": format_text(grid).splitlines(),
                "start": list(start_cell), "goal": list(goal_cell)}

    @app.get("/api/sessions/{session_id}")
    def state(session_id: str, since: int = 0) -> dict[str, Any]:
        session = get(session_id)
        finished = next((e for e in reversed(session.events) if e["type"] in ("finished", "error")), None)
        return {"events": session.events[since:], "pending": session.pending, "snapshot": session.snapshot(),
                "done": session.done, "finished": finished}

    @app.post("/api/sessions/{session_id}/decision")
    async def decide(session_id: str, request: Request) -> dict[str, Any]:
        session = get(session_id)
        try:
            body = await request.json()
        except ValueError:
            raise BadRequest("the decision must be JSON.") from None
        if not isinstance(body, dict):
            raise BadRequest("the decision must be a JSON object.")
        try:
            decision = parse_decision(body)
        except ValueError as error:
            raise BadRequest(str(error)) from None
        ok, message = session.decide(decision)
        return {"ok": ok, "message": message}

    @app.get("/api/sessions/{session_id}/transcript")
    def transcript(session_id: str) -> JSONResponse:
        session = get(session_id)
        return JSONResponse(session.transcript(),
                            headers={"content-disposition": f'attachment; filename="transcript-{session_id}.json"'})

    @app.get("/api/sessions/{session_id}/figure.png")
    def figure(session_id: str) -> Response:
        session = get(session_id)
        if session.result is None:
            raise BadRequest("the figure is ready when the run has finished.")
        from llmastar.viz import draw, figure_title

        import matplotlib.pyplot as plt

        buffer = io.BytesIO()
        drawn = draw(session.problem.grid, session.problem.start, session.problem.goal, session.result,
                     figure_title(session.settings.planner, session.map_name, session.result,
                                  session.problem.start, session.problem.goal))
        drawn.savefig(buffer, format="png")
        plt.close(drawn)
        return Response(buffer.getvalue(), media_type="image/png",
                        headers={"content-disposition": f'attachment; filename="path-{session_id}.png"'})

    return app


def _point_yaml_at_upload(path: Path, folder: Path) -> None:
    """A ROS YAML names its image; point it at the image uploaded beside it, never at a client path."""
    import yaml

    try:
        data = yaml.safe_load(path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError) as error:
        raise BadRequest(f"the YAML file cannot be read ({error}).") from None
    images = [p for p in folder.iterdir() if p.stem == "map-image"]
    if not isinstance(data, dict) or not images:
        raise BadRequest("a ROS map needs the YAML file and its image (PGM or PNG) uploaded together.")
    data["image"] = images[0].name
    path.write_text(yaml.safe_dump(data))
