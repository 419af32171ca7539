"""The browser front end: a FastAPI app serving one static page and a small JSON API over sessions.

Safe to leave running: every request must be addressed to this server (Host) and not come from another
site (Origin), the API wants the token, the page can name only a built-in map, an upload or a file of
the `--maps` folder (by name), and only the LLMs the server was started with. Sessions are bounded
(session_store), errors are one sentence with the details in the server's log, and a session's events
stream to the page (Server-Sent Events), with polling kept as the fallback.
"""

from __future__ import annotations

import asyncio
import contextlib
import io
import json
import logging
import secrets
import shutil
import tempfile
import threading
from collections.abc import AsyncIterator
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from fastapi import Depends, FastAPI, File, Form, HTTPException, Request, UploadFile
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse, RedirectResponse, Response, StreamingResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from llmastar.advisors import setup_text
from llmastar.errors import LlmastarError
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.grid.core import parse_cell
from llmastar.grid.load import MapSpec, load_map
from llmastar.grid.text import format_text
from llmastar.hitl.baselines import baseline_rows, card_row
from llmastar.hitl.decisions import parse_decision
from llmastar.hitl.guard import COOKIE, guard, presented_token, token_matches
from llmastar.hitl.page_spec import form_schema, page_spec
from llmastar.hitl.replay import READABLE, outcome, replay, transcript_spec
from llmastar.hitl.server_config import ServerConfig
from llmastar.hitl.session import MODES, Session
from llmastar.hitl.session_store import SessionStore, StoreFull
from llmastar.plan_spec import PlanSpec, server_files
from llmastar.registry import planner_entry, steerable_planners
from llmastar.search.problem import Problem

MAX_SIDE = 256
MAX_TRANSCRIPT_BYTES = 20_000_000
ROUTING_SENTENCES = {
    404: "there is no such address on this server.",
    405: "this address does not take that method.",
}
STATIC_TYPES = {".js": "text/javascript", ".css": "text/css"}
#: Seconds between intermediate results pushed to a page that watches the search (no event needed).
WATCH_EVERY_S = 0.25
UPLOAD_SUFFIXES = (".txt", ".map", ".yaml", ".yml", ".pgm", ".png", ".bmp")
MAP_SUFFIXES = (".txt", ".map", ".yaml", ".yml", ".png", ".pgm", ".bmp")
STEERABLE = tuple(steerable_planners())
REAP_EVERY_S = 5.0
log = logging.getLogger("llmastar.web")


class BadRequest(Exception):
    """A request the person can fix; its message is shown on the page."""


async def _save_upload(upload: UploadFile, folder: Path, stem: str, limit: int) -> Path:
    suffix = Path(upload.filename or "").suffix.lower()
    if suffix not in UPLOAD_SUFFIXES:
        raise BadRequest(f"a map file must end in {', '.join(UPLOAD_SUFFIXES)}, not '{suffix or 'nothing'}'.")
    data = await upload.read(limit + 1)
    if len(data) > limit:
        raise BadRequest(f"the upload is larger than {limit // (1024 * 1024)} MiB.")
    path = folder / f"{stem}{suffix}"
    path.write_bytes(data)
    return path


def folder_maps(config: ServerConfig) -> list[str]:
    """The map files the `--maps` folder offers: plain files inside it, links resolved, nothing outside."""
    if config.maps_dir is None:
        return []
    root = config.maps_dir.resolve()
    return sorted(p.name for p in root.iterdir() if p.suffix.lower() in MAP_SUFFIXES and _inside(root, p))


def _inside(root: Path, path: Path) -> bool:
    resolved = path.resolve()
    return resolved.is_file() and resolved.is_relative_to(root)


def resolve_map_name(config: ServerConfig, name: str) -> MapSpec:
    """A built-in map, or a file of the `--maps` folder named by its file name; never a path."""
    if name.lower() in PAPER_MAPS:
        return load_map(name.lower())
    if name in folder_maps(config):
        assert config.maps_dir is not None
        path = config.maps_dir.resolve() / name
        try:
            return load_map(str(path))
        except LlmastarError as error:
            raise BadRequest(str(error).replace(str(path), name)) from None
    offered = "the built-in maps and the files of its map folder" if config.maps_dir else "the built-in maps"
    if "/" in name or "\\" in name:  # never echo a path, even the caller's own
        raise BadRequest(f"a map is named, never given as a path; this server offers {offered} (see /api/maps).")
    raise BadRequest(f"there is no map named {name[:60]!r} here; this server offers {offered} (see /api/maps).")


def create_app(config: ServerConfig | None = None) -> FastAPI:
    config = config or ServerConfig()
    store = SessionStore(config.max_running, config.max_kept, config.keep_seconds, config.idle_stop_seconds)
    uploads = tempfile.TemporaryDirectory(prefix="llmastar-uploads-")
    stopping = threading.Event()

    def reaper() -> None:
        while not stopping.wait(REAP_EVERY_S):
            store.reap()

    @contextlib.asynccontextmanager
    async def lifespan(_: FastAPI) -> AsyncIterator[None]:
        thread = threading.Thread(target=reaper, daemon=True, name="llmastar-reaper")
        thread.start()
        yield
        stopping.set()
        store.close()
        uploads.cleanup()

    app = FastAPI(title="llmastar", docs_url=None, redoc_url=None, openapi_url=None, lifespan=lifespan)
    app.state.config, app.state.store, app.state.uploads = config, store, uploads
    app.middleware("http")(guard(config))

    def error(message: str, status: int) -> JSONResponse:
        return JSONResponse({"error": message}, status_code=status)

    @app.exception_handler(BadRequest)
    async def bad_request(_: Request, failure: BadRequest) -> JSONResponse:
        return error(str(failure), 400)

    @app.exception_handler(StoreFull)
    async def full(_: Request, failure: StoreFull) -> JSONResponse:
        return error(str(failure), 429)

    @app.exception_handler(LlmastarError)
    async def domain_error(_: Request, failure: LlmastarError) -> JSONResponse:
        log.info("refused: %s", failure)
        return error(str(failure).replace(uploads.name, "the upload"), 400)

    @app.exception_handler(StarletteHTTPException)
    async def http_error(_: Request, failure: StarletteHTTPException) -> JSONResponse:
        """Routing's own refusals (no such address, a wrong method) are sentences too."""
        detail = str(failure.detail)
        if not detail.endswith("."):
            detail = ROUTING_SENTENCES.get(failure.status_code, f"the server refused that ({detail.lower()}).")
        return error(detail, failure.status_code)

    @app.exception_handler(RequestValidationError)
    async def malformed(_: Request, failure: RequestValidationError) -> JSONResponse:
        fields = [str(e.get("loc", ["", "?"])[-1]) for e in failure.errors()]
        return error(f"the request's field '{fields[0] if fields else '?'}' is missing or malformed.", 422)

    @app.exception_handler(Exception)
    async def unexpected(_: Request, failure: Exception) -> JSONResponse:
        log.exception("unexpected error in a request")
        return error("the server could not do that; the details are in its log.", 500)

    def get(session_id: str) -> Session:
        session = store.get(session_id)
        if session is None:
            raise HTTPException(404, "there is no such session (finished sessions are kept for a while only).")
        return session

    @app.get("/", response_class=HTMLResponse)
    def page(request: Request) -> Response:
        if not token_matches(config, presented_token(request)):
            return HTMLResponse(
                "<p>Open the URL that <code>llmastar serve</code> printed: it carries the token.</p>", status_code=401
            )
        if "token" in request.query_params:  # keep the token in a cookie, out of the address bar and history
            moved = RedirectResponse("/", status_code=303)
            moved.set_cookie(COOKIE, config.token, httponly=True, samesite="strict")
            return moved
        return HTMLResponse(resources.files("llmastar.hitl").joinpath("static/index.html").read_text(encoding="utf-8"))

    @app.get("/api/maps")
    def maps() -> list[dict[str, Any]]:
        built_in = [{"name": name, "start": list(m.start), "goal": list(m.goal)} for name, m in PAPER_MAPS.items()]
        return built_in + [{"name": name, "start": None, "goal": None} for name in folder_maps(config)]

    @app.get("/api/maps/{name}")
    def map_rows(name: str) -> dict[str, Any]:
        """A map's cells, so the page can show and edit it before a run."""
        return _map_view(resolve_map_name(config, name), name)

    @app.post("/api/map-preview")
    async def map_preview(file: UploadFile = File(...), image: UploadFile | None = File(None)) -> dict[str, Any]:
        """An uploaded map's cells (any format the server reads), so the page can edit it."""
        with tempfile.TemporaryDirectory(prefix="llmastar-preview-") as scratch:
            loaded, name = await _load_upload(file, image, Path(scratch), config.max_upload_bytes)
        if loaded.grid.height > MAX_SIDE or loaded.grid.width > MAX_SIDE:
            raise BadRequest(f"the page edits maps up to {MAX_SIDE}x{MAX_SIDE}.")
        return _map_view(loaded, name)

    @app.get("/static/{name}")
    def static(name: str) -> Response:
        """The page's modules and style (no secrets: served without the token, as the page's HTML is)."""
        kind = STATIC_TYPES.get(Path(name).suffix)
        folder = resources.files("llmastar.hitl").joinpath("static")
        if kind is None or "/" in name or not folder.joinpath(name).is_file():
            raise HTTPException(404, "there is no such file.")
        return Response(folder.joinpath(name).read_text(encoding="utf-8"), media_type=kind)

    @app.get("/api/planners")
    def planners() -> list[dict[str, str]]:
        return [{"name": name, "help": planner_entry(name).summary} for name in STEERABLE]

    @app.get("/api/llms")
    def llms() -> list[str]:
        return list(config.llms)

    @app.get("/api/status")
    def status() -> dict[str, int]:
        store.reap()
        return {**store.counts(), "max_running": config.max_running, "max_kept": config.max_kept}

    @app.get("/api/spec-schema")
    def spec_schema() -> dict[str, Any]:
        """The plan spec's options the page may set, from the spec itself: the page builds its form from it."""
        schema = form_schema()
        return {
            **schema,
            "planners": [
                {
                    "name": n,
                    "help": planner_entry(n).summary,
                    "reads": [f for f in schema["fields"] if planner_entry(n).reads(f)],
                }
                for n in STEERABLE
            ],
            "llms": list(config.llms),
            "modes": list(MODES),
        }

    async def requested(form: PlanForm, folder: Path) -> tuple[Problem, PlanSpec, str]:
        """The problem and plan spec a page's form asks for, each part checked in one sentence."""
        if form.planner not in STEERABLE:
            raise BadRequest(f"the page steers {', '.join(STEERABLE)}, not '{form.planner[:40]}'.")
        chosen_llm = form.llm or next(iter(config.llms))
        if chosen_llm not in config.llms:
            raise BadRequest(f"this server offers the LLMs {', '.join(config.llms)}; '{chosen_llm[:60]}' is not one.")
        plan = page_spec(form.spec, form.planner, config.llms[chosen_llm])
        if form.file is not None and form.file.filename:
            folder.mkdir(exist_ok=True)
            loaded, name = await _load_upload(form.file, form.image, folder, config.max_upload_bytes)
        elif form.map_name:
            loaded, name = resolve_map_name(config, form.map_name), form.map_name
        else:
            raise BadRequest("pick a map or upload a map file.")
        grid = loaded.grid
        if grid.height > MAX_SIDE or grid.width > MAX_SIDE:
            raise BadRequest(
                f"the page plans on maps up to {MAX_SIDE}x{MAX_SIDE}; this one is {grid.height}x{grid.width}."
            )
        start_cell = parse_cell(form.start, "start") if form.start else loaded.start
        goal_cell = parse_cell(form.goal, "goal") if form.goal else loaded.goal
        if start_cell is None or goal_cell is None:
            raise BadRequest("click the map to place the start and the goal.")
        problem = plan.problem(grid, start_cell, goal_cell)
        invalid = problem.invalid_status()
        if invalid is not None:
            raise BadRequest(f"cannot plan: {invalid.value.replace('_', ' ')}.")
        return problem, plan, name

    @app.post("/api/sessions")
    async def create(form: PlanForm = Depends(plan_form), mode: str = Form("approve-each")) -> dict[str, Any]:
        if mode not in MODES:
            raise BadRequest(f"mode must be one of {', '.join(MODES)}.")
        store.reserve()
        session_id = secrets.token_urlsafe(12)
        folder = Path(uploads.name) / session_id
        try:
            problem, plan, name = await requested(form, folder)
        except BaseException:
            shutil.rmtree(folder, ignore_errors=True)
            raise
        session = Session(problem, name, plan, mode=mode)
        store.add(session_id, session, folder if folder.exists() else None)
        session.start()
        return _created(session_id, session)

    @app.post("/api/setup")
    async def setup(form: PlanForm = Depends(plan_form)) -> dict[str, str]:
        """The set-up the advisor would be told for this form, before any run (rules included)."""
        with tempfile.TemporaryDirectory(prefix="llmastar-setup-") as scratch:
            problem, plan, _ = await requested(form, Path(scratch) / "upload")
        return {"setup": setup_text(plan, problem)}

    @app.post("/api/replays")
    async def replayed(file: UploadFile = File(...)) -> dict[str, Any]:
        """A transcript loaded back: it replays on the server, and the page shows it like a session."""
        data = await file.read(MAX_TRANSCRIPT_BYTES + 1)
        if len(data) > MAX_TRANSCRIPT_BYTES:
            raise BadRequest(f"a transcript may be {MAX_TRANSCRIPT_BYTES // 1_000_000} MB at most.")
        try:
            transcript = json.loads(data.decode("utf-8"))
        except (UnicodeDecodeError, ValueError):
            raise BadRequest("that file is not a JSON transcript.") from None
        if not isinstance(transcript, dict) or transcript.get("version") not in READABLE:
            raise BadRequest("that file is not an llmastar session transcript.")
        rows = transcript.get("map", {}).get("rows") if isinstance(transcript.get("map"), dict) else None
        if not isinstance(rows, list) or len(rows) > MAX_SIDE or any(len(str(r)) > MAX_SIDE for r in rows):
            raise BadRequest(f"the transcript's map must be up to {MAX_SIDE}x{MAX_SIDE}.")
        named = server_files(transcript_spec(transcript))
        if named:
            raise BadRequest(
                f"a transcript replayed here may not name files on the server ({', '.join(named)}); "
                "replay it with `llmastar replay` where those files are."
            )
        store.reserve()
        session = await asyncio.to_thread(replay, transcript)
        session_id = secrets.token_urlsafe(12)
        store.add(session_id, session, None)
        same = outcome(session.transcript()["result"]) == outcome(transcript.get("result"))
        return {**_created(session_id, session), "same_result": same}

    @app.get("/api/sessions/{session_id}")
    def state(session_id: str, since: int = 0) -> dict[str, Any]:
        return _state(get(session_id), since)

    @app.get("/api/sessions/{session_id}/events")
    async def events(session_id: str, since: int = 0) -> StreamingResponse:
        session = get(session_id)

        async def stream() -> AsyncIterator[str]:
            seen, shown, quiet = max(since, 0), None, 0.0
            while True:
                await asyncio.to_thread(session.wait_for_event, seen, WATCH_EVERY_S)
                store.get(session_id)  # a page that listens counts as polling
                payload = _state(session, seen)
                moved = _progress_mark(payload["snapshot"])
                quiet += WATCH_EVERY_S
                if not payload["events"] and moved == shown and not payload["done"] and quiet < 15.0:
                    continue  # nothing new: the search has not moved since the last push
                seen += len(payload["events"])
                shown, quiet = moved, 0.0
                yield f"data: {json.dumps(payload)}\n\n"
                if payload["done"] and seen >= len(session.events):
                    return

        return StreamingResponse(stream(), media_type="text/event-stream", headers={"cache-control": "no-store"})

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
        except ValueError as failure:
            raise BadRequest(str(failure)) from None
        # In a worker thread: an undo waits for the planner to let go of its run (an LLM reply may be on its way).
        ok, message = await asyncio.to_thread(session.decide, decision)
        return {"ok": ok, "message": message}

    @app.get("/api/sessions/{session_id}/llm")
    def exchanges(session_id: str, last: int = 3) -> list[dict[str, str]]:
        """The last questions the LLM was asked and its raw replies, for the person to judge a proposal."""
        return get(session_id).llm_exchanges(min(max(last, 1), 20))

    @app.get("/api/sessions/{session_id}/conversation")
    def talk(session_id: str) -> list[dict[str, Any]]:
        return get(session_id).conversation()

    @app.get("/api/sessions/{session_id}/baselines")
    def baselines(session_id: str) -> dict[str, Any]:
        """The result card: this run beside textbook A*, weighted A* and greedy best-first on the same map."""
        session = get(session_id)
        record = session.transcript()["result"]
        return {
            "run": card_row(record) if record else None,
            "baselines": baseline_rows(session.problem, session.map_name),
        }

    @app.get("/api/sessions/{session_id}/transcript")
    def transcript(session_id: str) -> JSONResponse:
        return JSONResponse(
            get(session_id).transcript(),
            headers={"content-disposition": f'attachment; filename="transcript-{session_id}.json"'},
        )

    @app.get("/api/sessions/{session_id}/figure.png")
    def figure(session_id: str) -> Response:
        session = get(session_id)
        if session.result is None:
            raise BadRequest("the figure is ready when the run has finished.")
        import matplotlib.pyplot as plt

        from llmastar.viz import draw, figure_title

        buffer = io.BytesIO()
        drawn = draw(
            session.problem.grid,
            session.problem.start,
            session.problem.goal,
            session.result,
            figure_title(
                session.spec.planner, session.map_name, session.result, session.problem.start, session.problem.goal
            ),
        )
        drawn.savefig(buffer, format="png")
        plt.close(drawn)
        return Response(
            buffer.getvalue(),
            media_type="image/png",
            headers={"content-disposition": f'attachment; filename="path-{session_id}.png"'},
        )

    return app


@dataclass(frozen=True)
class PlanForm:
    """The page's form for a plan: a map (named or uploaded), start and goal, planner, LLM, plan options."""

    map_name: str
    start: str
    goal: str
    planner: str
    llm: str
    spec: str
    file: UploadFile | None
    image: UploadFile | None


def plan_form(
    map_name: str = Form(""),
    start: str = Form(""),
    goal: str = Form(""),
    planner: str = Form("llm-astar"),
    llm: str = Form(""),
    spec: str = Form("{}"),
    file: UploadFile | None = File(None),
    image: UploadFile | None = File(None),
) -> PlanForm:
    """Read once for every route that takes the form (a run, the set-up preview)."""
    return PlanForm(map_name, start, goal, planner, llm, spec, file, image)


def _map_view(loaded: MapSpec, name: str) -> dict[str, Any]:
    return {
        "name": name,
        "rows": format_text(loaded.grid).splitlines(),
        "start": list(loaded.start) if loaded.start else None,
        "goal": list(loaded.goal) if loaded.goal else None,
    }


def _created(session_id: str, session: Session) -> dict[str, Any]:
    """The session as the page draws it: the map as given, and apart from it the cells that only the
    robot's footprint blocks (empty for a point robot)."""
    problem = session.problem
    footprint = problem.costmap.inflated if problem.costmap is not None else None
    return {
        "id": session_id,
        "map": session.map_name,
        "rows": format_text(problem.map_grid).splitlines(),
        "footprint": [] if footprint is None else [[int(i), int(j)] for i, j in zip(*footprint.nonzero())],
        "start": list(problem.start),
        "goal": list(problem.goal),
        "spec": session.spec.to_json(),
    }


def _progress_mark(snapshot: dict[str, Any]) -> tuple[Any, ...]:
    """What tells one intermediate result from the next: the search's size, its stage, where it is."""
    return (snapshot.get("expanded"), snapshot.get("stages"), len(snapshot.get("path", [])), snapshot.get("current"))


def _state(session: Session, since: int) -> dict[str, Any]:
    events = session.events[since:]
    finished = next((e for e in reversed(session.events) if e["type"] in ("finished", "error")), None)
    # Done when the ending event is there: the session sets its result a moment before it emits the event,
    # and a poll in between must not read "done" without "finished".
    return {
        "events": events,
        "pending": session.pending,
        "snapshot": session.snapshot(),
        "done": finished is not None,
        "finished": finished,
    }


async def _load_upload(file: UploadFile, image: UploadFile | None, folder: Path, limit: int) -> tuple[MapSpec, str]:
    if image is not None and image.filename:
        await _save_upload(image, folder, "map-image", limit)
    path = await _save_upload(file, folder, "map", limit)
    if path.suffix in (".yaml", ".yml"):
        _point_yaml_at_upload(path, folder)
    name = Path(file.filename or "map").name[:60]
    try:
        return load_map(str(path)), name
    except LlmastarError as failure:  # name the person's file, not the server's folder
        raise BadRequest(str(failure).replace(str(path), name).replace(str(folder), "upload")) from None


def _point_yaml_at_upload(path: Path, folder: Path) -> None:
    """A ROS YAML names its image; point it at the image uploaded beside it, never at a client path."""
    import yaml

    try:
        data = yaml.safe_load(path.read_text())
    except (yaml.YAMLError, UnicodeDecodeError):
        raise BadRequest("the YAML file cannot be read as YAML.") from None
    images = [p for p in folder.iterdir() if p.stem == "map-image"]
    if not isinstance(data, dict) or not images:
        raise BadRequest("a ROS map needs the YAML file and its image (PGM or PNG) uploaded together.")
    data["image"] = images[0].name
    path.write_text(yaml.safe_dump(data))
