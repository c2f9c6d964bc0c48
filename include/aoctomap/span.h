// A view of contiguous elements: a pointer and a count.
//
// The public headers compile as C++17 (OMPL 1.5 and ROS 2 Humble users build with it), and
// std::span is C++20; Debian 12's Boost (1.74) has no boost::span. The library uses this one type
// in every language mode, so a C++17 consumer links against the same signatures the library was
// built with.
#pragma once

#include <cstddef>
#include <iterator>
#include <type_traits>
#include <utility>

namespace aoctomap
{
    template <typename T>
    class Span
    {
        // A container whose data() points at elements this span may view (std::vector, std::array,
        // built-in arrays), and which is not itself a Span.
        template <typename C>
        using ViewableContainer = std::enable_if_t<
            !std::is_same_v<std::remove_cv_t<std::remove_reference_t<C>>, Span> &&
            std::is_convertible_v<std::remove_pointer_t<decltype(std::data(std::declval<C &>()))> (*)[], T (*)[]> &&
            std::is_convertible_v<decltype(std::size(std::declval<C &>())), std::size_t>>;

    public:
        using element_type = T;
        using value_type = std::remove_cv_t<T>;
        using size_type = std::size_t;
        using pointer = T *;
        using reference = T &;
        using iterator = T *;

        constexpr Span() noexcept = default;
        constexpr Span(T *data, std::size_t size) noexcept
          : data_(data)
          , size_(size)
        {
        }
        template <typename C, typename = ViewableContainer<C>>
        constexpr Span(C &&container) noexcept
          : data_(std::data(container))
          , size_(std::size(container))
        {
        }
        /// Span<T> to Span<const T>.
        template <typename U, typename = std::enable_if_t<std::is_convertible_v<U (*)[], T (*)[]>>>
        constexpr Span(const Span<U> &other) noexcept
          : data_(other.data())
          , size_(other.size())
        {
        }

        constexpr T *data() const noexcept { return data_; }
        constexpr std::size_t size() const noexcept { return size_; }
        constexpr bool empty() const noexcept { return size_ == 0; }
        constexpr T &operator[](std::size_t i) const noexcept { return data_[i]; }
        constexpr T &front() const noexcept { return data_[0]; }
        constexpr T &back() const noexcept { return data_[size_ - 1]; }
        constexpr T *begin() const noexcept { return data_; }
        constexpr T *end() const noexcept { return data_ + size_; }

    private:
        T *data_ = nullptr;
        std::size_t size_ = 0;
    };
}  // namespace aoctomap
