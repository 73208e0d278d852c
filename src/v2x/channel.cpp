// Placeholder until the radio channel core lands.
