% The report's MATLAB listing (its Listings 2 and 3), with the OCR transcription errors
% corrected as docs/physics.md lists them, run in GNU Octave to give an independent
% reference for the faithful mode. Writes report_listing_octave.csv: every 100th step of
% each experiment (t = 0, 0.1, ..., 20), full precision; and report_listing_reversals.csv:
% each experiment's count of sign changes of xdot over all 20 001 steps (zeros skipped).
% Run from this folder:
%   octave-cli --no-gui report_listing.m
1;

function q_all = simulate_cart_pendulum_dynamics(f, q0, q_dot0, t, m1, m2, l, g)
  if nargin < 5, m1 = 1; end
  if nargin < 6, m2 = 0.3; end
  if nargin < 7, l = 0.5; end
  if nargin < 8, g = 9.81; end
  T = length(t);
  q = zeros(2, T);
  q_dot = zeros(2, T);
  q_ddot = zeros(2, T);
  q(:,1) = q0;
  q_dot(:,1) = q_dot0;
  for i = 1:T-1
    M = [m1+m2, m2*l*cos(q(2,i)); m2*l*cos(q(2,i)), m2*l^2];
    C = [0, -m2*l*sin(q(2,i)); 0, 0] * q_dot(:,i).^2;
    G = [0; m2*g*l*sin(q(2,i))];
    q_ddot(:,i) = M \ ([f(t(i)); 0]-C-G);
    dt = t(i+1)-t(i);
    q_dot(:,i+1) = q_dot(:,i) + q_ddot(:,i)*dt;
    q(:,i+1) = q(:,i) + q_dot(:,i)*dt + 0.5*q_ddot(:,i)*dt^2;
  end
  q_all = [q; q_dot];
end

t = 0:0.001:20;
runs = {
  {@(t) 0,            [0; deg2rad(-60)], 0.3},
  {@(t) 2*sin(pi*t),  [0; 0],            0.3},
  {@(t) 2*cos(pi*t),  [0; 0],            0.3},
  {@(t) 2*sin(pi*t),  [0; deg2rad(-60)], 1},
};
out = fopen('report_listing_octave.csv', 'w');
fprintf(out, 'experiment,t,x,theta,xdot,thetadot\n');
rev = fopen('report_listing_reversals.csv', 'w');
fprintf(rev, 'experiment,reversals\n');
for e = 1:4
  r = runs{e};
  s = simulate_cart_pendulum_dynamics(r{1}, r{2}, [0; 0], t, 1, r{3});
  for i = 1:100:length(t)
    fprintf(out, '%d,%.17g,%.17g,%.17g,%.17g,%.17g\n', e, t(i), s(1,i), s(2,i), s(3,i), s(4,i));
  end
  signs = sign(s(3, s(3,:) != 0));
  fprintf(rev, '%d,%d\n', e, sum(signs(2:end) != signs(1:end-1)));
end
fclose(out);
fclose(rev);
