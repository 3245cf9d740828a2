"""``swarmatlas study``: define a study, hand out participant links, export the data.

Every command works on a data folder (``--data-dir``, default ``SWARMATLAS_DATA_DIR`` or
``./data``), the one ``swarmatlas serve --data-dir`` serves; the server may be running. A study
is given by its id or its exact name. Bad input prints one line and exits with code 2.

- ``study create FILE.json``: the definition ``POST /api/studies`` takes (checked by the same
  schema). Studies need an admin token: ``SWARMATLAS_ADMIN_TOKEN`` or ``--admin-token-file``,
  the same the server will use.
- ``study participants STUDY --add N``: N new participants; prints ``code<TAB>link`` lines (the
  links are shown once). Without ``--add``: each participant's progress. ``--revoke CODE``.
- ``study export STUDY --out DIR``: ``decisions.csv`` (one row per decision),
  ``answers.csv`` (one row per questionnaire answer), ``study.json`` (everything) and
  ``results.json`` (the results table).
- ``study list``: the studies of the data folder.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import socket
import sys
from pathlib import Path
from typing import Any

from swarmatlas.cli.common import fail, positive_int


def add_study_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``study create|participants|export|list``."""
    study = subparsers.add_parser("study", help="user studies: define, participants, export")
    sub = study.add_subparsers(dest="study_command", required=True, metavar="COMMAND")

    def data_dir(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--data-dir",
            type=Path,
            default=None,
            metavar="DATA",
            help="the server's data folder (default SWARMATLAS_DATA_DIR or ./data)",
        )

    create = sub.add_parser("create", help="define a study from a JSON file")
    create.add_argument("file", type=Path, metavar="FILE.json")
    create.add_argument(
        "--admin-token-file",
        type=Path,
        default=None,
        metavar="PATH",
        help="the admin token's file (owner-only), as for serve; or SWARMATLAS_ADMIN_TOKEN",
    )
    data_dir(create)
    create.set_defaults(func=run_create)

    people = sub.add_parser("participants", help="add participants (prints links) or list them")
    people.add_argument("study", metavar="STUDY", help="the study's id or exact name")
    people.add_argument(
        "--add",
        type=positive_int("--add", 1, 200),
        default=None,
        metavar="N",
        help="add N participants and print their links",
    )
    people.add_argument("--revoke", default=None, metavar="CODE", help="revoke a participant")
    people.add_argument(
        "--base-url",
        default=None,
        metavar="URL",
        help="the address participants open (default SWARMATLAS_PUBLIC_URL, else this "
        "machine's name and SWARMATLAS_PORT)",
    )
    data_dir(people)
    people.set_defaults(func=run_participants)

    export = sub.add_parser("export", help="write the study's data for analysis into a folder")
    export.add_argument("study", metavar="STUDY")
    export.add_argument("--out", type=Path, required=True, metavar="DIR")
    data_dir(export)
    export.set_defaults(func=run_export)

    listing = sub.add_parser("list", help="the studies of a data folder")
    data_dir(listing)
    listing.set_defaults(func=run_list)
    return study


def _settings(args: argparse.Namespace, **extra: Any) -> Any:
    from swarmatlas.config import Settings

    overrides = {k: v for k, v in extra.items() if v is not None}
    if args.data_dir is not None:
        overrides["data_dir"] = args.data_dir
    return Settings(**overrides)


def _engine(settings: Any) -> Any:
    from swarmatlas.store.db import init_db, make_engine

    engine = make_engine(settings.db_url)
    init_db(engine)
    return engine


def run_create(args: argparse.Namespace) -> int:
    from pydantic import ValidationError
    from sqlmodel import Session

    from swarmatlas.api.errors import sentence
    from swarmatlas.api.study_schemas import StudyCreate, study_fields
    from swarmatlas.config import AdminTokenError
    from swarmatlas.errors import SwarmAtlasError
    from swarmatlas.studies import definition, participants

    try:
        settings = _settings(args, admin_token_file=args.admin_token_file)
        if settings.admin_secret() is None:
            return fail(
                "studies need an admin token: set SWARMATLAS_ADMIN_TOKEN or pass "
                "--admin-token-file PATH (the server must use the same)"
            )
        body = StudyCreate.model_validate_json(args.file.read_bytes())
        with Session(_engine(settings)) as db:
            study = definition.create_study(db, **study_fields(body))
            public = participants.study_public(db, study)
    except ValidationError as exc:
        first = exc.errors()[0]
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        return fail(f"{args.file}: {sentence(dict(first))}{more}")
    except (AdminTokenError, SwarmAtlasError, OSError) as exc:
        return fail(str(exc))
    print(f"study {public.id}: {public.name} ({len(public.conditions)} conditions, {public.order})")
    return 0


def base_url(settings: Any, given: str | None) -> str:
    if given:
        return given
    if settings.public_url:
        return str(settings.public_url)
    host = settings.host
    if host in {"0.0.0.0", "::", ""}:
        host = socket.gethostname()
    return f"http://{host}:{settings.port}"


def run_participants(args: argparse.Namespace) -> int:
    from sqlalchemy.exc import IntegrityError
    from sqlmodel import Session

    from swarmatlas.errors import SwarmAtlasError
    from swarmatlas.store import studies as rows
    from swarmatlas.studies import participants

    try:
        settings = _settings(args)
        with Session(_engine(settings)) as db:
            study = rows.find_study(db, ref=args.study)
            if args.revoke is not None:
                found = [p for p in rows.list_participants(db, study_id=study.id or 0)]
                match = [p for p in found if p.code == args.revoke.strip().upper()]
                if not match:
                    return fail(f"--revoke: study {study.id} has no participant {args.revoke!r}")
                rows.revoke(db, participant_id=match[0].id or 0)
                print(f"revoked {match[0].code}")
            if args.add is not None:
                links = participants.add_participants(
                    db, study=study, count=args.add, base_url=base_url(settings, args.base_url)
                )
                for link in links:
                    print(f"{link.code}\t{link.url}")
            elif args.revoke is None:
                for p in participants.list_participants_public(db, study=study):
                    state = "revoked" if p.revoked else p.stage
                    print(f"{p.code}\t{p.done}/{p.total} done\t{state}")
    except IntegrityError:  # the server (or another command) added participants just then
        return fail("participants were added by another process at the same moment; run it again")
    except (SwarmAtlasError, OSError) as exc:
        return fail(str(exc))
    return 0


def run_export(args: argparse.Namespace) -> int:
    from swarmatlas.errors import SwarmAtlasError

    try:
        data = asyncio.run(_export(args))
    except (SwarmAtlasError, OSError) as exc:
        return fail(str(exc))
    print(
        f"{len(data['decisions'])} decisions of {len(data['participants'])} participants "
        f"in {args.out}",
        file=sys.stderr,
    )
    return 0


async def _export(args: argparse.Namespace) -> dict[str, Any]:
    from swarmatlas.sessions.manager import SessionManager
    from swarmatlas.sessions.services import build_services
    from swarmatlas.store import studies as rows
    from swarmatlas.studies.export import answers_csv, decisions_csv
    from swarmatlas.studies.service import Studies

    settings = _settings(args, workers=0, resume_sessions=False)
    services = build_services(settings, render_url_prefix="/api/renders")
    try:
        with services.db() as db:
            study = rows.find_study(db, ref=args.study)
            data = await Studies(services, SessionManager(services)).export(
                db, study=study, now=rows.now()
            )
    finally:
        services.close()
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "decisions.csv").write_text(decisions_csv(data), encoding="utf-8")
    (args.out / "answers.csv").write_text(answers_csv(data), encoding="utf-8")
    (args.out / "study.json").write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    results = json.dumps(data["results"], indent=1) + "\n"
    (args.out / "results.json").write_text(results, encoding="utf-8")
    return data


def run_list(args: argparse.Namespace) -> int:
    from sqlmodel import Session

    from swarmatlas.errors import SwarmAtlasError
    from swarmatlas.store import studies as rows
    from swarmatlas.studies import participants

    try:
        with Session(_engine(_settings(args))) as db:
            for study in rows.list_studies(db):
                p = participants.study_public(db, study)
                print(f"{p.id}\t{p.name}\t{p.finished}/{p.participants} finished")
    except (SwarmAtlasError, OSError) as exc:
        return fail(str(exc))
    return 0
