# see bench/README
