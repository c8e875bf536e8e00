// What every consumer check compiles: one program using tempo as an outside project would.
// Shared by the three consumer projects so that they cannot drift apart.
#include <tempo/tempo.hpp>

#include <iostream>

int main() {
    using tempo::allen::relation;
    const tempo::allen::relation_set possible =
        tempo::allen::compose(relation::overlaps, relation::during);
    tempo::constraint_network<tempo::interval_algebra> network(3);
    network.set(0, 1, {relation::meets});
    network.set(1, 2, {relation::during});
    const bool consistent = tempo::enforce_path_consistency(network).consistent;
    try {
        (void)tempo::allen::parse_relation("sometimes");
    } catch (const tempo::input_error& e) {
        std::cout << "tempo consumer ok: o;d = " << possible << ", 0 to 2: " << network(0, 2)
                  << "; " << e.what() << '\n';
        return consistent && possible.size() == 3 ? 0 : 1;
    }
    return 1;
}
