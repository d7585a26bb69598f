#include <iostream>
int main() { std::cout << "dem_platform: under construction\n"; return 0; }
