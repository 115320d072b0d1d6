int dz_main() { return 0; }
