#include <bendlab/energies/bending/kl_director.hpp>

namespace bendlab {

template class Term<KLDirectorTan>;

}  // namespace bendlab
