// placeholder until the CLI lands
#include <shade/shade.hpp>
int main() { return 0; }
