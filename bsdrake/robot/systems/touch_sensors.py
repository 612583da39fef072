"""Touch sensors: the plant's contact results as two booleans per module.

Each module carries a pad on its left (+y) and right (-y) face (see
``bsdrake.robot.sdf``).  A sensor reads true when its pad is in contact with
anything (an obstacle, another leg).  The output is computed only when
someone asks for it, so it costs nothing in a GA evaluation.  With a
`dropout` probability each reading is lost (reads no contact), drawn from
(seed, time) so that the same scenario reads the same.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import SceneGraphInspector
from pydrake.multibody.plant import ContactResults
from pydrake.systems.framework import BasicVector, Context, LeafSystem


class TouchSensors(LeafSystem):
    """Input `contact_results`; output `touch`: [leg0 m0 left, leg0 m0 right, ...]."""

    def __init__(
        self, inspector: SceneGraphInspector, pad_names: Sequence[str], dropout: float = 0.0, seed: int = 0
    ):
        super().__init__()
        self._dropout, self._seed = dropout, seed
        index_of_name = {name: i for i, name in enumerate(pad_names)}
        self._index_of_geometry = {}
        for geometry_id in inspector.GetAllGeometryIds():
            index = index_of_name.get(inspector.GetName(geometry_id).split("::")[-1])
            if index is not None:
                self._index_of_geometry[geometry_id] = index
        missing = set(index_of_name.values()) - set(self._index_of_geometry.values())
        if missing:
            raise ValueError(f"touch pads not in the scene graph: {sorted(missing)[:5]} ...")
        self._size = len(pad_names)
        self.DeclareAbstractInputPort("contact_results", AbstractValue.Make(ContactResults()))
        self.DeclareVectorOutputPort("touch", self._size, self._calc_touch)

    def _calc_touch(self, context: Context, output: BasicVector) -> None:
        results: ContactResults = self.get_input_port(0).Eval(context)
        touch = np.zeros(self._size)
        for i in range(results.num_point_pair_contacts()):
            pair = results.point_pair_contact_info(i).point_pair()
            for geometry_id in (pair.id_A, pair.id_B):
                index = self._index_of_geometry.get(geometry_id)
                if index is not None:
                    touch[index] = 1.0
        for i in range(results.num_hydroelastic_contacts()):
            surface = results.hydroelastic_contact_info(i).contact_surface()
            for geometry_id in (surface.id_M(), surface.id_N()):
                index = self._index_of_geometry.get(geometry_id)
                if index is not None:
                    touch[index] = 1.0
        if self._dropout > 0:
            microseconds = int(round(context.get_time() * 1e6))
            lost = np.random.default_rng([self._seed, microseconds]).random(self._size) < self._dropout
            touch[lost] = 0.0
        output.SetFromVector(touch)
