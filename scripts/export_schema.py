"""Write the JSON Schema of aircraft spec files to src/upsetlab/model/schema/aircraft-1.json."""

import json
from pathlib import Path

from upsetlab.model.spec import AircraftSpec

out = (
    Path(__file__).resolve().parents[1]
    / "src"
    / "upsetlab"
    / "model"
    / "schema"
    / "aircraft-1.json"
)
out.write_text(json.dumps(AircraftSpec.json_schema(), indent=1) + "\n")
print(f"wrote {out}")
