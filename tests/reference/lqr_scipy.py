"""Reference values for crates/cart-pendulum/tests/lqr.rs: the LQR gain K = R⁻¹ Bᵀ P of the
upright linearisation, P from scipy's `solve_continuous_are` (LAPACK's Schur method, an
independent solver from the crate's Newton–Kleinman iteration), and the closed-loop eigenvalues.

Run from this directory: `python3 lqr_scipy.py > lqr_scipy.csv`.
The Rust tests read only the CSV; this script documents where its numbers came from.
"""
import numpy as np
import scipy
import scipy.linalg

CASES = [
    # name, m1, m2, l, g, b_cart, b_pivot, k_spring, q_x, q_theta, q_xdot, q_thetadot, r
    ("defaults", 1.0, 0.3, 0.5, 9.81, 0.0, 0.0, 0.0, 10.0, 100.0, 1.0, 1.0, 1.0),
    ("cheap_force", 1.0, 0.3, 0.5, 9.81, 0.0, 0.0, 0.0, 10.0, 100.0, 1.0, 1.0, 0.01),
    ("damped_spring", 2.0, 1.0, 0.8, 9.81, 1.5, 0.1, 50.0, 1.0, 10.0, 0.0, 0.0, 0.1),
    ("heavy_bob", 0.2, 5.0, 1.3, 3.7, 0.05, 0.3, 0.0, 100.0, 1000.0, 10.0, 1.0, 5.0),
]


def upright(m1, m2, l, g, b_cart, b_pivot, k_spring):
    M0 = np.array([[m1 + m2, -m2 * l], [-m2 * l, m2 * l * l]])
    K = np.diag([k_spring, -m2 * g * l])
    D = np.diag([b_cart, b_pivot])
    Minv = np.linalg.inv(M0)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ K, -Minv @ D]])
    B = np.concatenate([np.zeros(2), Minv @ np.array([1.0, 0.0])]).reshape(4, 1)
    return A, B


print(f"# scipy {scipy.__version__}, numpy {np.__version__}")
header = ["case", "m1", "m2", "l", "g", "b_cart", "b_pivot", "k_spring"]
header += ["q_x", "q_theta", "q_xdot", "q_thetadot", "r"]
header += [f"k{i}" for i in range(4)]
header += [f"eig{k}_{part}" for k in range(4) for part in ("re", "im")]
print(",".join(header))
for name, *numbers in CASES:
    params, weights = numbers[:7], numbers[7:]
    A, B = upright(*params)
    Q = np.diag(weights[:4])
    R = np.array([[weights[4]]])
    P = scipy.linalg.solve_continuous_are(A, B, Q, R)
    K = np.linalg.solve(R, B.T @ P).ravel()
    eig = sorted(scipy.linalg.eigvals(A - B @ K.reshape(1, 4)), key=lambda z: (z.real, z.imag))
    row = [name] + [repr(float(v)) for v in numbers]
    row += [repr(float(v)) for v in K]
    row += [repr(float(p)) for z in eig for p in (z.real, z.imag)]
    print(",".join(row))
