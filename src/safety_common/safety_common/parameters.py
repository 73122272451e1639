"""Declare a node's parameters once, from a table that tests compare with config/*.yaml.

Each package keeps a ROS-free tuple of `ParamSpec` in its core; the node declares them with
descriptors through `declare_all`, and a plain pytest checks that `config/<pkg>.yaml` has the
same names and defaults. A node given invalid values at start-up (a parameters file, launch
arguments) refuses to start with a `ParameterError` naming every bad value; an invalid update
of a running node is rejected with the reason, and an accepted one is logged with its old value.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

import yaml


class ParameterError(ValueError):
    """A node's parameters are invalid; the message names the node and every bad value."""


@dataclass(frozen=True)
class ParamSpec:
    """One parameter: name, default, description and, for numbers, an inclusive range."""

    name: str
    default: Any
    description: str
    minimum: float | None = None
    maximum: float | None = None
    read_only: bool = False
    choices: tuple[str, ...] | None = None  # for strings: the accepted values

    def check(self, value: Any) -> str | None:
        """Return why `value` is not acceptable, or None when it is."""
        if isinstance(self.default, bool) != isinstance(value, bool):
            return f'{self.name} must be a {type(self.default).__name__}, got {value!r}'
        if isinstance(self.default, int) and not isinstance(self.default, bool) \
                and (not isinstance(value, int) or isinstance(value, bool)):
            return f'{self.name} must be an integer, got {value!r}'
        if isinstance(self.default, (int, float)) and not isinstance(self.default, bool):
            if not isinstance(value, (int, float)) or isinstance(value, bool):
                return f'{self.name} must be a number, got {value!r}'
            if not math.isfinite(float(value)):
                return f'{self.name} must be finite, got {value!r}'
            if self.minimum is not None and value < self.minimum:
                return f'{self.name}={value} is below its minimum {self.minimum}'
            if self.maximum is not None and value > self.maximum:
                return f'{self.name}={value} is above its maximum {self.maximum}'
        elif isinstance(self.default, str):
            if not isinstance(value, str):
                return f'{self.name} must be a string, got {value!r}'
            if self.choices is not None and value not in self.choices:
                return f'{self.name}={value!r} is not one of {list(self.choices)}'
        elif isinstance(self.default, (list, tuple)):
            return self._check_list(value)
        return None

    def _check_list(self, value: Any) -> str | None:
        if isinstance(value, (str, bytes)) or not hasattr(value, '__iter__'):
            return f'{self.name} must be a list, got {value!r}'
        items = list(value)
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.default):
            return None
        for i, v in enumerate(items):
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                return f'{self.name}[{i}] must be a number, got {v!r}'
            if not math.isfinite(float(v)):
                return f'{self.name}[{i}] must be finite, got {v!r}'
            if self.minimum is not None and v < self.minimum:
                return f'{self.name}[{i}]={v} is below its minimum {self.minimum}'
            if self.maximum is not None and v > self.maximum:
                return f'{self.name}[{i}]={v} is above its maximum {self.maximum}'
        return None
        return None


def load_node_config(path: str | Path, node_name: str) -> dict[str, Any]:
    """Return the `ros__parameters` of `node_name` in a ROS parameters file."""
    with open(path, encoding='utf-8') as f:
        data = yaml.safe_load(f) or {}
    try:
        return dict(data[node_name]['ros__parameters'])
    except (KeyError, TypeError) as e:
        raise ValueError(f'{path}: no {node_name}.ros__parameters section') from e


def defaults(specs: Iterable[ParamSpec]) -> dict[str, Any]:
    """Return the defaults of `specs` as a name -> value mapping."""
    return {s.name: s.default for s in specs}


def validate(specs: Iterable[ParamSpec], values: Mapping[str, Any]) -> list[str]:
    """Return the reasons why `values` are not acceptable for the parameters in `specs`."""
    by_name = {s.name: s for s in specs}
    reasons = []
    for name, value in values.items():
        spec = by_name.get(name)
        if spec is None:
            continue  # parameters owned by rclpy itself, e.g. use_sim_time
        reason = spec.check(value)
        if reason:
            reasons.append(reason)
    return reasons


def declare_all(node, specs: Iterable[ParamSpec]) -> dict[str, Any]:
    """Declare every parameter of `specs` on `node` with a descriptor; return their values.

    Also installs a set-parameters callback that rejects out-of-range or ill-typed updates
    with a reason (rclpy itself rejects changes to read-only parameters), and logs every
    accepted change: these parameters change safety behaviour, so each change is on record.
    """
    from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                    SetParametersResult)

    from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException

    specs = tuple(specs)
    values = {}
    reasons = []
    # the values given at start-up (--params-file, -p); rclpy keeps them here until declared
    overrides = getattr(node, '_parameter_overrides', {})
    for spec in specs:
        descriptor = ParameterDescriptor(description=spec.description, read_only=spec.read_only)
        if isinstance(spec.default, float) and spec.minimum is not None and spec.maximum is not None:
            descriptor.floating_point_range = [FloatingPointRange(
                from_value=float(spec.minimum), to_value=float(spec.maximum), step=0.0)]
        elif (isinstance(spec.default, int) and not isinstance(spec.default, bool)
              and spec.minimum is not None and spec.maximum is not None):
            descriptor.integer_range = [IntegerRange(
                from_value=int(spec.minimum), to_value=int(spec.maximum), step=0)]
        given = overrides.get(spec.name)
        if given is not None:
            reason = spec.check(given.value)
            if reason is None and isinstance(spec.default, float) and isinstance(given.value, int) \
                    and not isinstance(given.value, bool):
                reason = f'{spec.name} must be a floating-point number: write {given.value}.0'
            if reason:
                reasons.append(reason)
                continue
        try:
            values[spec.name] = node.declare_parameter(spec.name, spec.default, descriptor).value
        except (InvalidParameterTypeException, InvalidParameterValueException) as e:
            reasons.append(str(e))
    reasons += validate(specs, values)
    if reasons:
        raise ParameterError(f'{node.get_name()}: invalid parameters: ' + '; '.join(reasons))

    def _on_set_parameters(params):
        reasons = validate(specs, {p.name: p.value for p in params})
        return SetParametersResult(successful=not reasons, reason='; '.join(reasons))

    def _on_parameters_set(params):
        for p in params:
            if p.name in current:
                node.get_logger().warning(f'parameter {p.name} changed from '
                                          f'{current[p.name]!r} to {p.value!r}')
                current[p.name] = p.value

    current = dict(values)
    node.add_on_set_parameters_callback(_on_set_parameters)
    node.add_post_set_parameters_callback(_on_parameters_set)
    return values
