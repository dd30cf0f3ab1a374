"""Reading robot description files safely.

Every XML file is first parsed with :mod:`defusedxml`, which refuses DTDs with entity
declarations (billion laughs), external entities and external DTDs; only a file that passes
is handed to the real parsers (yourdfpy / Pinocchio / MuJoCo).
"""

from __future__ import annotations

from pathlib import Path
from xml.etree.ElementTree import Element

import defusedxml
import defusedxml.ElementTree as SafeET

from ..errors import UrmaError


def read_xml(path: str | Path, kind: str = "XML") -> Element:
    """Parse ``path`` safely and return its root element, or raise a one-line UrmaError."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise UrmaError("file not found", path=path) from None
    except IsADirectoryError:
        raise UrmaError("is a folder, not a file", path=path) from None
    except OSError as exc:
        raise UrmaError(f"cannot read ({exc.strerror})", path=path) from None
    if not data.strip():
        raise UrmaError(f"empty file (expected {kind})", path=path)
    try:
        root = SafeET.fromstring(data, forbid_dtd=False, forbid_entities=True, forbid_external=True)
    except defusedxml.EntitiesForbidden:
        raise UrmaError(f"refused: the {kind} declares entities (entity expansion is not allowed)", path=path) from None
    except defusedxml.ExternalReferenceForbidden:
        raise UrmaError(f"refused: the {kind} references external entities", path=path) from None
    except defusedxml.DTDForbidden:
        raise UrmaError(f"refused: the {kind} has a DTD", path=path) from None
    except SafeET.ParseError as exc:
        raise UrmaError(f"not valid {kind} ({exc}); the file may be truncated", path=path) from None
    except Exception as exc:  # any other parser failure is still the file's problem
        raise UrmaError(f"not valid {kind} ({exc})", path=path) from None
    return root


def detect_format(path: str | Path, root: Element) -> str:
    """``urdf`` or ``mjcf`` from the root tag."""
    if root.tag == "robot":
        return "urdf"
    if root.tag == "mujoco":
        return "mjcf"
    raise UrmaError(f"neither URDF (<robot>) nor MJCF (<mujoco>): root element is <{root.tag}>", path=path)
