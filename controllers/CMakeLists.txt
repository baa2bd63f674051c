# Header-only so far: the interface and the open-loop input.
