"""The walker's step and the walks made of it: one kernel (kernel.walker_row) run inside MuJoCo's
step (fused) or before it (stepped), the Walker over a batch, and `walk`, which records a walk."""
