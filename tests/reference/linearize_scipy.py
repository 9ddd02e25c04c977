"""Reference values for crates/cart-pendulum/tests/linearize.rs: A, B and the eigenvalues of the linearised
cart-pendulum, built from SPEC.md's formulas in numpy and solved by LAPACK (scipy).

Run from this directory: `python3 linearize_scipy.py > linearize_scipy.csv`.
The Rust tests read only the CSV; this script documents where its numbers came from.
"""
import numpy as np
import scipy
import scipy.linalg

CASES = [
    # name, m1, m2, l, g, b_cart, b_pivot, k_spring
    ("report", 1.0, 0.3, 0.5, 9.81, 0.0, 0.0, 0.0),
    ("spring", 1.0, 0.3, 0.5, 9.81, 0.0, 0.0, 20.0),
    ("damped", 1.0, 0.3, 0.5, 9.81, 0.4, 0.02, 0.0),
    ("damped_spring", 2.0, 1.0, 0.8, 9.81, 1.5, 0.1, 50.0),
    ("heavy_bob", 0.2, 5.0, 1.3, 3.7, 0.05, 0.3, 7.0),
    ("overdamped", 1.0, 0.3, 0.5, 9.81, 30.0, 2.0, 5.0),
]

def linearize(m1, m2, l, g, b_cart, b_pivot, k_spring, about):
    c = 1.0 if about == "down" else -1.0
    M0 = np.array([[m1 + m2, m2 * l * c], [m2 * l * c, m2 * l * l]])
    K = np.diag([k_spring, m2 * g * l * c])
    D = np.diag([b_cart, b_pivot])
    Minv = np.linalg.inv(M0)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ K, -Minv @ D]])
    B = np.concatenate([np.zeros(2), Minv @ np.array([1.0, 0.0])])
    eig = scipy.linalg.eigvals(A)
    eig = sorted(eig, key=lambda z: (z.real, z.imag))
    return A, B, eig

print(f"# scipy {scipy.__version__}, numpy {np.__version__}")
header = ["case", "about", "m1", "m2", "l", "g", "b_cart", "b_pivot", "k_spring"]
header += [f"a{i}{j}" for i in range(4) for j in range(4)]
header += [f"b{i}" for i in range(4)]
header += [f"eig{k}_{part}" for k in range(4) for part in ("re", "im")]
print(",".join(header))
for name, *params in CASES:
    for about in ("down", "up"):
        A, B, eig = linearize(*params, about)
        row = [name, about] + [repr(float(p)) for p in params]
        row += [repr(float(v)) for v in A.flatten()]
        row += [repr(float(v)) for v in B]
        for z in eig:
            row += [repr(float(z.real)), repr(float(z.imag))]
        print(",".join(row))
