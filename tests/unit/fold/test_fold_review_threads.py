"""Threads evaluating one fold system at once (kfea.fold.assembly.FoldSystem keeps the work
array of the hinge tangent blocks between evaluations): every tangent equals, bit for bit,
the one evaluated alone at the same coordinates."""

import math
import threading

import numpy as np

from kfea.fold import FoldSystem, Stiffness, from_pattern
from kfea.fold.solvers import support_dofs
from kfea.pattern.generators.miura import miura_ori


def test_threads_evaluating_one_system_get_their_own_tangents():
    model = from_pattern(miura_ori(12, 12, gamma=math.radians(60)))
    system = FoldSystem(model, Stiffness(modulus=3e9, thickness=2e-4, fold="linear", fold_k=0.1))
    pattern = system.tangent_pattern(np.setdiff1d(np.arange(system.n_dof), support_dofs(model)))
    rng = np.random.default_rng(0)
    states = [model.nodes + 1e-3 * rng.standard_normal(model.nodes.shape) for _ in range(4)]
    theta0 = system.theta_flat
    alone = [system.evaluate(x, theta0, pattern=pattern).stiffness.data for x in states]
    wrong = []

    def work(k):
        for it in range(12):
            i = (k + it) % len(states)
            data = system.evaluate(states[i], theta0, pattern=pattern).stiffness.data
            if not np.array_equal(data, alone[i]):
                wrong.append((k, it))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert wrong == []
