"""Bundles: a zip file of models and results for sharing between stores.

``manifest.json`` holds the rows (models with their parents and tags, results with their
provenance, tags and parents; format ``upsetlab.bundle/1``) and ``blobs/<sha256>`` the array
blobs, each checked against its name on import. Importing keeps ids: a result already present
is skipped, so importing a bundle twice changes nothing.
"""

from __future__ import annotations

import json
import zipfile
from collections.abc import Sequence
from datetime import datetime
from pathlib import Path
from typing import Any

import sqlalchemy as sa

from upsetlab.errors import InputError
from upsetlab.store import codec
from upsetlab.store import schema as S
from upsetlab.store.api import Store, flatten_params

FORMAT = "upsetlab.bundle/1"


def _iso(t: datetime) -> str:
    return t.isoformat()


def export_bundle(
    store: Store, path: str | Path, ids: Sequence[str] | None = None, *, models: bool = True
) -> dict[str, int]:
    """Write results and their models to a bundle file; returns the counts.

    Parameters
    ----------
    store
        The store to read.
    path
        Bundle file to write (replaced atomically).
    ids
        Result ids (default: every result, and every model).
    models
        With ``ids=None``: include every model (default True), not only those results use.
    """
    path = Path(path)
    rids = None if ids is None else [store._resolve_id(i) for i in ids]

    def get(conn):
        q = sa.select(S.results)
        if rids is not None:
            q = q.where(S.results.c.id.in_(rids))
        results = [dict(r._mapping) for r in conn.execute(q)]
        sel = [r["id"] for r in results]
        tags = [dict(r._mapping) for r in conn.execute(sa.select(S.result_tags))
                if r.result_id in set(sel)]  # fmt: skip
        parents = [dict(r._mapping) for r in conn.execute(sa.select(S.result_parents))
                   if r.result_id in set(sel)]  # fmt: skip
        mq = sa.select(S.models)
        all_models = {r.id: dict(r._mapping) for r in conn.execute(mq)}
        if rids is None and models:
            want = set(all_models)
        else:
            want = {r["model_id"] for r in results if r["model_id"] is not None}
            frontier = list(want)
            while frontier:  # parents of the models too
                pid = all_models[frontier.pop()]["parent_id"]
                if pid is not None and pid not in want:
                    want.add(pid)
                    frontier.append(pid)
        mtags = [dict(r._mapping) for r in conn.execute(sa.select(S.model_tags))
                 if r.model_id in want]  # fmt: skip
        hashes = sorted({r["blob_hash"] for r in results if r["blob_hash"]})
        return (
            results,
            tags,
            parents,
            [all_models[i] for i in sorted(want)],
            all_models,
            mtags,
            hashes,
        )

    results, tags, parents, mods, all_models, mtags, hashes = store._read(get)
    uid_of = {i: m["uid"] for i, m in all_models.items()}
    manifest = {
        "format": FORMAT,
        "models": [
            {**{k: v for k, v in m.items() if k not in ("id", "parent_id", "created_at")},
             "created_at": _iso(m["created_at"]),
             "parent": uid_of.get(m["parent_id"]),
             "tags": sorted(t["tag"] for t in mtags if t["model_id"] == m["id"])}
            for m in mods
        ],
        "results": [
            {**{k: v for k, v in r.items() if k not in ("model_id", "created_at")},
             "created_at": _iso(r["created_at"]),
             "model": uid_of.get(r["model_id"]),
             "tags": sorted(t["tag"] for t in tags if t["result_id"] == r["id"]),
             "parents": sorted(p["parent_id"] for p in parents if p["result_id"] == r["id"])}
            for r in results
        ],
    }  # fmt: skip
    tmp = path.with_name(path.name + ".part")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_STORED) as z:
        z.writestr("manifest.json", json.dumps(manifest, indent=1))
        for h in hashes:
            data = store._read(lambda conn, h=h: conn.execute(
                sa.select(S.blobs.c.data).where(S.blobs.c.hash == h)).scalar_one())  # fmt: skip
            z.writestr(f"blobs/{h}", data)
    tmp.replace(path)
    return {"models": len(mods), "results": len(results), "blobs": len(hashes)}


def import_bundle(store: Store, path: str | Path) -> dict[str, int]:
    """Add a bundle's models, results and blobs (one transaction; present ones skipped).

    Parameters
    ----------
    store
        The store to write.
    path
        Bundle file (from :func:`export_bundle`).
    """
    path = Path(path)
    try:
        z = zipfile.ZipFile(path)
        manifest = json.loads(z.read("manifest.json"))
    except (OSError, KeyError, zipfile.BadZipFile, json.JSONDecodeError) as exc:
        raise InputError(f"bundle {str(path)!r}: not an upsetlab bundle ({exc})") from None
    if manifest.get("format") != FORMAT:
        raise InputError(f"bundle {str(path)!r}: format {manifest.get('format')!r}, "
                         f"expected {FORMAT!r}")  # fmt: skip
    blobs: dict[str, bytes] = {}
    for r in manifest["results"]:
        h = r.get("blob_hash")
        if h and h not in blobs:
            data = z.read(f"blobs/{h}")
            if codec.digest(data) != h:
                raise InputError(f"bundle {str(path)!r}: blob {h[:12]} is damaged (hash differs)")
            blobs[h] = data
    z.close()

    def run(conn) -> dict[str, int]:
        counts = {"models": 0, "results": 0, "skipped": 0}
        ids: dict[str, int] = {}
        for m in manifest["models"]:
            row = conn.execute(sa.select(S.models.c.id).where(S.models.c.uid == m["uid"])).first()
            if row is not None:
                ids[m["uid"]] = row.id
                continue
            version, name = int(m["version"]), m["name"]
            clash = conn.execute(sa.select(S.models.c.content_hash).where(
                S.models.c.name == name, S.models.c.version == version)).first()  # fmt: skip
            if clash is not None:  # the same name@version here with other content: next number
                version = int(conn.execute(sa.select(sa.func.max(S.models.c.version)).where(
                    S.models.c.name == name)).scalar()) + 1  # fmt: skip
            vals = {k: m[k] for k in ("uid", "name", "content_hash", "spec", "description",
                                      "host", "package_version", "provenance")}  # fmt: skip
            vals.update(version=version, created_at=datetime.fromisoformat(m["created_at"]),
                        parent_id=ids.get(m.get("parent")))  # fmt: skip
            ids[m["uid"]] = conn.execute(S.models.insert().values(**vals)).inserted_primary_key[0]
            for t in m.get("tags", []):
                conn.execute(S.model_tags.insert().values(model_id=ids[m["uid"]], tag=t))
            counts["models"] += 1
        for h, data in blobs.items():
            conn.execute(store._insert_ignore(S.blobs).values(
                hash=h, format=codec.BLOB_FORMAT, size=len(data), data=data,
                created_at=datetime.now()))  # fmt: skip
        for r in manifest["results"]:
            if conn.execute(sa.select(S.results.c.id).where(S.results.c.id == r["id"])).first():
                counts["skipped"] += 1
                continue
            vals: dict[str, Any] = {k: r[k] for k in (
                "id", "kind", "model_name", "model_hash", "host", "package_version", "inputs",
                "options", "label", "data", "blob_hash")}  # fmt: skip
            vals.update(created_at=datetime.fromisoformat(r["created_at"]),
                        model_id=ids.get(r.get("model")))  # fmt: skip
            conn.execute(S.results.insert().values(**vals))
            for t in r.get("tags", []):
                conn.execute(S.result_tags.insert().values(result_id=r["id"], tag=t))
            for p in r.get("parents", []):
                conn.execute(S.result_parents.insert().values(result_id=r["id"], parent_id=p))
            params = flatten_params(json.loads(r["options"]))
            params = flatten_params(json.loads(r["inputs"]), out=params)
            if params:
                conn.execute(S.result_params.insert(), [
                    {"result_id": r["id"], "name": k[:200], "num": n, "text": t}
                    for k, (n, t) in params.items()])  # fmt: skip
            counts["results"] += 1
        return counts

    return store._write(run)
