"""Fast constructors for the frozen records a co-simulation step builds (states, sensors, snapshots).

A frozen dataclass's ``__init__`` sets each field through ``object.__setattr__``, one call per field.
:func:`constructor` gives a function with the same signature (names, defaults, default factories) that
fills the instance's slots in one compiled call (cosim/_step.c ``record``): the same object, equal field by
field (tested), for classes that are frozen dataclasses with ``__slots__`` and no ``__post_init__``. Without
the compiled extension it is the class itself.
"""

from __future__ import annotations

import dataclasses
import types
from collections.abc import Callable
from typing import Any, TypeVar, cast

try:  # the compiled record builder (cosim/_step.c, built by pip install); the class itself otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

T = TypeVar("T")


def constructor(cls: type[T]) -> Callable[..., T]:
    """``cls(...)`` for a frozen slots dataclass ``cls``, the same arguments and result, built faster."""
    params = getattr(cls, "__dataclass_params__", None)
    fields = dataclasses.fields(cast("Any", cls)) if dataclasses.is_dataclass(cls) else ()
    members = tuple(cls.__dict__.get(f.name) for f in fields)
    usable = (
        _step is not None and params is not None and params.frozen and "__slots__" in cls.__dict__
        and not hasattr(cls, "__post_init__") and all(f.init for f in fields)
        and all(isinstance(m, types.MemberDescriptorType) for m in members)
    )
    if not usable:
        return cls
    names = [f.name for f in fields]
    env: dict[str, Any] = {"_record": _step.record, "_cls": cls, "_members": members, "_MISSING": dataclasses.MISSING}
    args, prologue = [], []
    for f in fields:
        if f.default is not dataclasses.MISSING:
            env[f"_d_{f.name}"] = f.default
            args.append(f"{f.name}=_d_{f.name}")
        elif f.default_factory is not dataclasses.MISSING:
            env[f"_f_{f.name}"] = f.default_factory
            args.append(f"{f.name}=_MISSING")
            prologue.append(f"    if {f.name} is _MISSING:\n        {f.name} = _f_{f.name}()\n")
        else:
            args.append(f.name)
    src = (f"def new_{cls.__name__}({', '.join(args)}):\n" + "".join(prologue)
           + f"    return _record(_cls, _members, {', '.join(names)})\n")
    exec(src, env)  # noqa: S102 - generated from the dataclass's own field names, as dataclasses does
    fn = env[f"new_{cls.__name__}"]
    fn.__doc__ = f"{cls.__name__}(...), built by cosim.records.constructor."
    fn.record_class = cls  # what it builds (benchmarks swap the class back in for a before/after figure)
    return cast("Callable[..., T]", fn)
