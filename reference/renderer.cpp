// The Renderer's construction and facts; its stages live in one file each (camera.cpp,
// intersect.cpp, shadows.cpp, shade.cpp, trace.cpp, render.cpp).
#include "world.h"

namespace luz::ref {

template <class Real>
Renderer<Real>::Renderer(const Scene& scene, Options options) : world_(std::make_unique<World<Real>>(scene, options)) {}

template <class Real>
Renderer<Real>::~Renderer() = default;
template <class Real>
Renderer<Real>::Renderer(Renderer&&) noexcept = default;
template <class Real>
Renderer<Real>& Renderer<Real>::operator=(Renderer&&) noexcept = default;

template <class Real>
const Scene& Renderer<Real>::scene() const {
    return world_->scene;
}
template <class Real>
std::size_t Renderer<Real>::bvh_node_count() const {
    return world_->bvh.node_count();
}

template class Renderer<float>;
template class Renderer<double>;

}  // namespace luz::ref
