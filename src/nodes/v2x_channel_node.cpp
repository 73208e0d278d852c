// Placeholder until the radio channel node lands (this commit only sets up the build).
int main() { return 1; }
