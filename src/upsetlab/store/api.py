"""The store: save and load models and results, query them, remove, collect garbage.

>>> from upsetlab.store import Store
>>> st = Store()                          # UPSETLAB_DB or the default SQLite file
>>> rid = st.save(trim_result, tags=["baseline"], model=spec)
>>> st.load(rid)                          # the same TrimResult, arrays bit for bit
>>> st.query(kind="trim", model="gtm", params={"V": (90, 110)})

Every save is one transaction: the blob, the result row, its tags, parents and parameters
appear together or not at all.
"""

from __future__ import annotations

import json
import math
import socket
import uuid
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import Any

import sqlalchemy as sa

from upsetlab.errors import InputError
from upsetlab.store import codec, engine, registry
from upsetlab.store import schema as S
from upsetlab.store.engine import StoreError


def package_version() -> str:
    try:
        from importlib.metadata import version

        return version("upsetlab")
    except Exception:  # noqa: BLE001 - not installed (source tree)
        return "0+unknown"


def _now() -> datetime:
    return datetime.now(UTC).replace(tzinfo=None)


def _host() -> str:
    return socket.gethostname()[:200]


def _json(data: Any) -> str:
    """Canonical JSON of provenance data (numbers exact; NaN/inf and arrays refused)."""
    from upsetlab.results import jsonable

    return codec.canonical_json(jsonable(data, default=str))


def flatten_params(value: Any, prefix: str = "", out: dict | None = None, depth: int = 0) -> dict:
    """Scalar leaves of nested inputs/options as ``{"a.b.0": (number, text)}`` (schema v2)."""
    out = {} if out is None else out
    if len(out) >= 500 or depth > 6:
        return out
    if isinstance(value, Mapping):
        for k, v in value.items():
            flatten_params(v, f"{prefix}.{k}" if prefix else str(k), out, depth + 1)
    elif isinstance(value, list | tuple):
        for i, v in enumerate(list(value)[:50]):
            flatten_params(v, f"{prefix}.{i}", out, depth + 1)
    elif isinstance(value, bool):
        out[prefix] = (1.0 if value else 0.0, "true" if value else "false")
    elif isinstance(value, int | float):
        v = float(value)
        out[prefix] = (v if math.isfinite(v) else None, None)
    elif isinstance(value, str):
        out[prefix] = (None, value[:1000])
    return out


def spec_hash(spec: Any) -> str:
    """Content hash of an aircraft spec: SHA-256 of its canonical JSON (internal units).

    Parameters
    ----------
    spec
        An :class:`~upsetlab.model.spec.AircraftSpec`.
    """
    return codec.digest(codec.canonical_json(spec.to_dict()).encode())


@dataclass
class ModelRecord:
    """A stored model version."""

    uid: str
    name: str
    version: int
    content_hash: str
    description: str
    parent: str | None
    created_at: datetime
    host: str
    package_version: str
    provenance: dict[str, Any]
    tags: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        d = dict(self.__dict__)
        d["created_at"] = self.created_at.isoformat() + "Z"
        return d


@dataclass
class ResultRecord:
    """A stored result's metadata (the object itself comes from :meth:`Store.load`)."""

    id: str
    kind: str
    model_name: str | None
    model_hash: str | None
    model_version: int | None
    created_at: datetime
    host: str
    package_version: str
    inputs: dict[str, Any]
    options: dict[str, Any]
    label: str
    blob_size: int
    tags: list[str] = field(default_factory=list)
    parents: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        d = dict(self.__dict__)
        d["created_at"] = self.created_at.isoformat() + "Z"
        return d


#: Called inside every save transaction just before it commits (tests interrupt a save here).
_before_commit = None


class Store:
    """A model and result store on SQLite (default) or PostgreSQL.

    Parameters
    ----------
    url
        ``sqlite:///PATH``, a plain path, or ``postgresql+psycopg://USER@HOST:PORT/DB``;
        default ``UPSETLAB_DB`` or the SQLite file in the user's data folder.
    create
        Initialise an empty database (default True).
    upgrade
        Migrate a database of an older schema (default False: :class:`StoreError` asks for
        ``upsetlab db upgrade``).

    Raises
    ------
    StoreError
        One line: not a database, truncated, not an upsetlab store, newer or older schema,
        cannot connect.
    """

    def __init__(self, url: str | None = None, *, create: bool = True, upgrade: bool = False):
        self.url = engine.resolve_url(url)
        path = engine.sqlite_path(self.url)
        if path is not None:
            engine.check_sqlite_file(path)
            if not create and not path.exists():  # (connecting would create an empty file)
                raise StoreError(f"database {str(path)!r} does not exist: run `upsetlab db init`")
        self._engine = engine.make_engine(self.url)
        try:
            self.revision = engine.check_schema(
                self._engine, self.url, create=create, upgrade_ok=upgrade
            )
        except StoreError:
            self._engine.dispose()
            raise
        except sa.exc.SQLAlchemyError as exc:
            self._engine.dispose()
            raise engine.translate(exc, self.url) from None

    # -- plumbing ------------------------------------------------------------------------------
    def close(self) -> None:
        """Release the connections (SQLite checkpoints its WAL into the file)."""
        self._engine.dispose()

    def __enter__(self) -> Store:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def _write(self, fn):
        try:
            return engine.retry_write(self._engine, fn)
        except sa.exc.SQLAlchemyError as exc:
            raise engine.translate(exc, self.url) from None

    def _read(self, fn):
        try:
            return engine.read(self._engine, fn)
        except sa.exc.SQLAlchemyError as exc:
            raise engine.translate(exc, self.url) from None

    @property
    def backend(self) -> str:
        return self._engine.dialect.name

    def _insert_ignore(self, table: sa.Table):
        if self.backend == "postgresql":
            from sqlalchemy.dialects.postgresql import insert
        else:
            from sqlalchemy.dialects.sqlite import insert
        return insert(table).on_conflict_do_nothing()

    # -- models --------------------------------------------------------------------------------
    def save_model(
        self,
        spec: Any,
        *,
        name: str | None = None,
        tags: Iterable[str] = (),
        parent: str | None = None,
        description: str | None = None,
        provenance: Mapping[str, Any] | None = None,
    ) -> ModelRecord:
        """Store an aircraft spec as a new version of ``name`` (default: the spec's name).

        Saving the content of the latest version again adds only the tags. ``parent`` names
        the model it was derived from (an impaired variant's nominal aircraft).
        """
        spec = _as_spec(spec)
        return self._write(
            lambda conn: self._save_model(conn, spec, name, tags, parent, description, provenance)
        )

    def _save_model(self, conn, spec, name, tags, parent, description, provenance):
        name = (name or spec.name).strip()
        if not name:
            raise InputError("save_model: name is empty")
        h = spec_hash(spec)
        last = conn.execute(
            sa.select(S.models).where(S.models.c.name == name).order_by(S.models.c.version.desc())
        ).first()
        if last is not None and last.content_hash == h:
            mid = last.id
        else:
            parent_id = None
            if parent is not None:
                prow = self._model_row(conn, parent)
                parent_id = prow.id
            mid = conn.execute(
                S.models.insert().values(
                    uid=uuid.uuid4().hex,
                    name=name,
                    version=(last.version + 1 if last else 1),
                    content_hash=h,
                    spec=codec.canonical_json(spec.to_dict()),
                    description=description if description is not None else spec.description,
                    parent_id=parent_id,
                    created_at=_now(),
                    host=_host(),
                    package_version=package_version(),
                    provenance=_json(provenance or {}),
                )  # fmt: skip
            ).inserted_primary_key[0]
        for t in set(tags):
            conn.execute(self._insert_ignore(S.model_tags).values(model_id=mid, tag=str(t)))
        return self._model_record(conn, conn.execute(
            sa.select(S.models).where(S.models.c.id == mid)).one())  # fmt: skip

    def _model_row(self, conn, name: str, version: int | None = None):
        q = sa.select(S.models).where(S.models.c.name == name)
        q = q.where(S.models.c.version == version) if version is not None else q
        row = conn.execute(q.order_by(S.models.c.version.desc())).first()
        if row is None:
            what = f"{name!r}" + (f" version {version}" if version is not None else "")
            raise InputError(f"model: {what} is not in the store {engine._safe(self.url)}")
        return row

    def _model_record(self, conn, row) -> ModelRecord:
        tags = conn.execute(
            sa.select(S.model_tags.c.tag).where(S.model_tags.c.model_id == row.id)
        ).scalars()
        parent = None
        if row.parent_id is not None:
            p = conn.execute(sa.select(S.models).where(S.models.c.id == row.parent_id)).first()
            parent = None if p is None else f"{p.name}@{p.version}"
        return ModelRecord(
            row.uid, row.name, row.version, row.content_hash, row.description, parent,
            row.created_at, row.host, row.package_version, json.loads(row.provenance),
            sorted(tags),
        )  # fmt: skip

    def load_model(self, name: str, version: int | None = None) -> Any:
        """The :class:`~upsetlab.model.spec.AircraftSpec` of a stored model (latest version)."""
        from upsetlab.model.spec import AircraftSpec

        row = self._read(lambda conn: self._model_row(conn, name, version))
        return AircraftSpec.from_dict(json.loads(row.spec), source=f"store model {name!r}")

    def find_model(self, name: str) -> Any | None:
        """The latest spec of ``name`` or None (the catalog's fallback)."""

        def get(conn):
            return conn.execute(
                sa.select(S.models.c.spec).where(S.models.c.name == name)
                .order_by(S.models.c.version.desc())
            ).first()  # fmt: skip

        row = self._read(get)
        if row is None:
            return None
        from upsetlab.model.spec import AircraftSpec

        return AircraftSpec.from_dict(json.loads(row.spec), source=f"store model {name!r}")

    def models(self, name: str | None = None, tag: str | None = None) -> list[ModelRecord]:
        """Stored model versions (all, or the history of ``name``), newest first."""

        def get(conn):
            q = sa.select(S.models)
            if name is not None:
                q = q.where(S.models.c.name == name)
            if tag is not None:
                q = q.where(S.models.c.id.in_(
                    sa.select(S.model_tags.c.model_id)
                    .where(S.model_tags.c.tag == tag)))  # fmt: skip
            rows = conn.execute(q.order_by(S.models.c.name, S.models.c.version.desc())).all()
            return [self._model_record(conn, r) for r in rows]

        return self._read(get)

    # -- results -------------------------------------------------------------------------------
    def save(
        self,
        result: Any,
        *,
        tags: Iterable[str] = (),
        kind: str | None = None,
        model: Any = None,
        inputs: Mapping[str, Any] | None = None,
        options: Mapping[str, Any] | None = None,
        parents: Sequence[str] = (),
        label: str = "",
    ) -> str:
        """Store a result (or an aircraft spec: :meth:`save_model`); returns its id.

        Parameters
        ----------
        result
            Any registered kind (:mod:`upsetlab.store.kinds`).
        tags
            Labels to find it by.
        model
            The aircraft spec (or compiled model) it was computed on: stored with the result
            (as a model version) and its content hash recorded; or the name of a stored model
            (its latest version). By default the result's own compiled model when it carries
            one (a trim).
        inputs, options
            Provenance merged over what the kind records itself (model name, motion, method).
        parents
            Ids of the results it came from.
        """
        if type(result).__name__ == "AircraftSpec":
            return self.save_model(result, tags=tags).uid
        entry = registry.kind_of(result, kind)
        desc = entry.describe(result)
        fields = entry.encode_fields(result)
        tree, blob = codec.encode(fields, registry.TYPES)
        data = json.dumps(tree, separators=(",", ":"), allow_nan=False)  # key order kept
        spec = _as_spec(model) if model is not None and not isinstance(model, str) else None
        if spec is None and model is None and hasattr(getattr(result, "model", None), "spec"):
            spec = result.model.spec
        model_name = model if isinstance(model, str) else (desc.model or (spec and spec.name))
        all_inputs = {**desc.inputs, **(inputs or {})}
        all_options = {**desc.options, **(options or {})}
        inputs_json, options_json = _json(all_inputs), _json(all_options)
        params = flatten_params(json.loads(options_json))
        params = flatten_params(json.loads(inputs_json), out=params)
        bhash = codec.digest(blob) if blob is not None else None
        rid = uuid.uuid4().hex
        parents = [self._resolve_id(p) for p in parents] if parents else []

        def run(conn):
            mid, mhash = None, None
            if spec is not None:
                rec = self._save_model(conn, spec, model_name, (), None, None, None)
                mhash = rec.content_hash
                mid = conn.execute(
                    sa.select(S.models.c.id).where(S.models.c.uid == rec.uid)
                ).scalar()
            elif isinstance(model, str):  # a stored model by name: its latest version
                row = conn.execute(sa.select(S.models.c.id, S.models.c.content_hash)
                                   .where(S.models.c.name == model)
                                   .order_by(S.models.c.version.desc())).first()  # fmt: skip
                if row is not None:
                    mid, mhash = row
            if blob is not None:
                conn.execute(self._insert_ignore(S.blobs).values(
                    hash=bhash, format=codec.BLOB_FORMAT, size=len(blob), data=blob,
                    created_at=_now()))  # fmt: skip
            conn.execute(S.results.insert().values(
                id=rid, kind=entry.name, model_name=model_name, model_hash=mhash, model_id=mid,
                created_at=_now(), host=_host(), package_version=package_version(),
                inputs=inputs_json, options=options_json, label=label, data=data,
                blob_hash=bhash))  # fmt: skip
            for t in sorted(set(tags)):
                conn.execute(S.result_tags.insert().values(result_id=rid, tag=str(t)))
            for p in dict.fromkeys(parents):
                conn.execute(S.result_parents.insert().values(result_id=rid, parent_id=p))
            if params:
                conn.execute(S.result_params.insert(), [
                    {"result_id": rid, "name": k[:200], "num": n, "text": t}
                    for k, (n, t) in params.items()])  # fmt: skip
            if _before_commit is not None:
                _before_commit()

        self._write(run)
        return rid

    def _resolve_id(self, rid: str) -> str:
        rid = str(rid).strip().lower()
        if len(rid) == 32:
            return rid
        if len(rid) < 4:
            raise InputError(f"id: {rid!r} is too short (give at least 4 characters)")
        found = self._read(lambda conn: conn.execute(
            sa.select(S.results.c.id).where(S.results.c.id.like(rid + "%")).limit(2)
        ).scalars().all())  # fmt: skip
        if not found:
            raise InputError(f"id: no result {rid!r} in the store {engine._safe(self.url)}")
        if len(found) > 1:
            raise InputError(f"id: {rid!r} matches several results; give more characters")
        return found[0]

    def load(self, rid: str) -> Any:
        """The stored result, rebuilt as the object that was saved."""
        rid = self._resolve_id(rid)

        def get(conn):
            row = conn.execute(
                sa.select(S.results.c.kind, S.results.c.data, S.blobs.c.data.label("blob"))
                .select_from(S.results.outerjoin(S.blobs, S.results.c.blob_hash == S.blobs.c.hash))
                .where(S.results.c.id == rid)
            ).first()  # fmt: skip
            if row is None:
                raise InputError(f"id: no result {rid!r} in the store {engine._safe(self.url)}")
            return row

        row = self._read(get)
        registry.ensure_builtin()
        if row.kind not in registry.KINDS:
            raise StoreError(f"result {rid}: kind {row.kind!r} is not known to this upsetlab")
        fields = codec.decode(json.loads(row.data), row.blob, registry.TYPES_BY_NAME)
        return registry.KINDS[row.kind].decode_fields(fields)

    def record(self, rid: str) -> ResultRecord:
        """Metadata of one result."""
        rid = self._resolve_id(rid)
        recs = self.query(ids=[rid])
        if not recs:
            raise InputError(f"id: no result {rid!r} in the store {engine._safe(self.url)}")
        return recs[0]

    def query(
        self,
        *,
        kind: str | None = None,
        model: str | None = None,
        model_hash: str | None = None,
        tag: str | Sequence[str] | None = None,
        since: datetime | None = None,
        until: datetime | None = None,
        params: Mapping[str, Any] | None = None,
        ids: Sequence[str] | None = None,
        limit: int | None = None,
    ) -> list[ResultRecord]:
        """Results matching every given condition, newest first.

        ``params`` maps a parameter name to a value (number or text, exact) or to a
        ``(low, high)`` range (``None`` for an open end). A name without a dot matches that
        leaf anywhere (``V`` matches ``motion.regulate.V``); a dotted name matches exactly.
        ``tag`` may be a list (all must be present). Times are UTC.
        """
        r = S.results
        q = sa.select(r, S.blobs.c.size, S.models.c.version.label("model_version")).select_from(
            r.outerjoin(S.blobs, r.c.blob_hash == S.blobs.c.hash).outerjoin(
                S.models, r.c.model_id == S.models.c.id)
        )  # fmt: skip
        if kind is not None:
            q = q.where(r.c.kind == kind)
        if model is not None:
            q = q.where(r.c.model_name == model)
        if model_hash is not None:
            q = q.where(r.c.model_hash == model_hash)
        for t in [tag] if isinstance(tag, str) else list(tag or ()):
            q = q.where(r.c.id.in_(sa.select(S.result_tags.c.result_id)
                                   .where(S.result_tags.c.tag == t)))  # fmt: skip
        if since is not None:
            q = q.where(r.c.created_at >= _utc(since))
        if until is not None:
            q = q.where(r.c.created_at <= _utc(until))
        if ids is not None:
            q = q.where(r.c.id.in_(list(ids)))
        for name, cond in (params or {}).items():
            p = S.result_params
            sub = sa.select(p.c.result_id)
            sub = sub.where(p.c.name == name if "." in name else
                            sa.or_(p.c.name == name, p.c.name.like("%." + name)))  # fmt: skip
            if isinstance(cond, tuple | list):
                lo, hi = cond
                if lo is not None:
                    sub = sub.where(p.c.num >= float(lo))
                if hi is not None:
                    sub = sub.where(p.c.num <= float(hi))
            elif isinstance(cond, bool):
                sub = sub.where(p.c.num == (1.0 if cond else 0.0))
            elif isinstance(cond, int | float):
                sub = sub.where(p.c.num == float(cond))
            else:
                sub = sub.where(p.c.text == str(cond))
            q = q.where(r.c.id.in_(sub))
        q = q.order_by(r.c.created_at.desc(), r.c.id)
        if limit is not None:
            q = q.limit(int(limit))

        def get(conn):
            rows = conn.execute(q).all()
            ids_ = [row.id for row in rows]
            tags: dict[str, list[str]] = {i: [] for i in ids_}
            parents: dict[str, list[str]] = {i: [] for i in ids_}
            for chunk in _chunks(ids_, 500):
                for a, b in conn.execute(sa.select(S.result_tags.c.result_id, S.result_tags.c.tag)
                                         .where(S.result_tags.c.result_id.in_(chunk))):  # fmt: skip
                    tags[a].append(b)
                for a, b in conn.execute(
                    sa.select(S.result_parents.c.result_id, S.result_parents.c.parent_id)
                    .where(S.result_parents.c.result_id.in_(chunk))):  # fmt: skip
                    parents[a].append(b)
            return [
                ResultRecord(
                    row.id,
                    row.kind,
                    row.model_name,
                    row.model_hash,
                    row.model_version,
                    row.created_at,
                    row.host,
                    row.package_version,
                    json.loads(row.inputs),
                    json.loads(row.options),
                    row.label,
                    int(row.size or 0),
                    sorted(tags[row.id]),
                    sorted(parents[row.id]),
                )  # fmt: skip
                for row in rows
            ]

        return self._read(get)

    def tag(self, rid: str, *tags: str) -> None:
        """Add tags to a stored result."""
        rid = self._resolve_id(rid)

        def run(conn):
            for t in tags:
                conn.execute(self._insert_ignore(S.result_tags).values(result_id=rid, tag=t))

        self._write(run)

    def remove(self, ids: Iterable[str]) -> int:
        """Delete results (their blobs go at the next :meth:`gc`); returns how many."""
        rids = [self._resolve_id(i) for i in ids]

        def run(conn):
            n = 0
            for chunk in _chunks(rids, 500):
                for t in (S.result_tags, S.result_parents, S.result_params):
                    conn.execute(t.delete().where(t.c.result_id.in_(chunk)))
                n += conn.execute(S.results.delete().where(S.results.c.id.in_(chunk))).rowcount
            return n

        return self._write(run)

    def remove_model(self, name: str, version: int | None = None) -> int:
        """Delete a model's versions (results keep their model name and hash)."""

        def run(conn):
            q = sa.select(S.models.c.id).where(S.models.c.name == name)
            if version is not None:
                q = q.where(S.models.c.version == version)
            mids = conn.execute(q).scalars().all()
            if not mids:
                raise InputError(f"model: {name!r} is not in the store {engine._safe(self.url)}")
            conn.execute(S.results.update().where(S.results.c.model_id.in_(mids))
                         .values(model_id=None))  # fmt: skip
            conn.execute(S.models.update().where(S.models.c.parent_id.in_(mids))
                         .values(parent_id=None))  # fmt: skip
            conn.execute(S.model_tags.delete().where(S.model_tags.c.model_id.in_(mids)))
            return conn.execute(S.models.delete().where(S.models.c.id.in_(mids))).rowcount

        return self._write(run)

    def gc(self, vacuum: bool = True) -> dict[str, int]:
        """Delete blobs no result points at (and, on SQLite, give the space back)."""

        def run(conn):
            used = sa.select(S.results.c.blob_hash).where(S.results.c.blob_hash.is_not(None))
            orphan = sa.select(sa.func.count(), sa.func.coalesce(sa.func.sum(S.blobs.c.size), 0)
                               ).where(S.blobs.c.hash.not_in(used))  # fmt: skip
            n, size = conn.execute(orphan).one()
            conn.execute(S.blobs.delete().where(S.blobs.c.hash.not_in(used)))
            return {"blobs_removed": int(n), "bytes_removed": int(size)}

        out = self._write(run)
        if vacuum and self.backend == "sqlite":
            raw = self._engine.raw_connection()  # outside any transaction (driver autocommit)
            try:
                raw.driver_connection.execute("VACUUM")
            finally:
                raw.close()
        return out

    def stats(self) -> dict[str, Any]:
        """Counts and sizes (for ``upsetlab db init`` / ``list``)."""

        def get(conn):
            c = {t: conn.execute(sa.select(sa.func.count()).select_from(getattr(S, t))).scalar()
                 for t in ("models", "results", "blobs")}  # fmt: skip
            c["blob_bytes"] = int(conn.execute(
                sa.select(sa.func.coalesce(sa.func.sum(S.blobs.c.size), 0))).scalar())  # fmt: skip
            return c

        out = self._read(get)
        out.update(url=engine._safe(self.url), schema_version=engine.version_of(self.revision))
        return out

    def check(self) -> list[str]:
        """Problems found: blobs whose bytes do not match their hash or do not open."""
        bad: list[str] = []

        def get(conn):
            for h, data in conn.execute(sa.select(S.blobs.c.hash, S.blobs.c.data)):
                if codec.digest(data) != h or not codec.blob_ok(data):
                    bad.append(h)

        self._read(get)
        return bad


def _chunks(seq: list, n: int):
    for i in range(0, len(seq), n):
        yield seq[i : i + n]


def _utc(t: datetime) -> datetime:
    if t.tzinfo is not None:
        t = t.astimezone(UTC).replace(tzinfo=None)
    return t


def _as_spec(model: Any) -> Any:
    if hasattr(model, "spec") and not hasattr(model, "to_yaml"):
        model = model.spec
    if not (hasattr(model, "to_dict") and hasattr(model, "to_yaml")):
        raise InputError(
            f"model: a {type(model).__qualname__} is not an AircraftSpec or a compiled model"
        )
    return model
