// The handle wrappers own exactly one reference: moves transfer it, destruction releases it.
// Checked through the driver's own reference count of a buffer.
#include "cl/handle.h"

#include "cl/error.h"
#include "cl_test_support.h"

#include <gtest/gtest.h>

#include <type_traits>

namespace luz {
namespace {

static_assert(!std::is_copy_constructible_v<Mem> && !std::is_copy_assignable_v<Mem>);
static_assert(std::is_nothrow_move_constructible_v<Mem> && std::is_nothrow_move_assignable_v<Mem>);

cl_uint references(cl_mem m) {
    cl_uint n = 0;
    check(clGetMemObjectInfo(m, CL_MEM_REFERENCE_COUNT, sizeof n, &n, nullptr), "clGetMemObjectInfo");
    return n;
}

TEST(Handle, MovesTransferAndDestructionReleases) {
    const Context ctx = test::test_context();
    cl_int err = CL_SUCCESS;
    Mem keeper(clCreateBuffer(ctx.context(), CL_MEM_READ_WRITE, 64, nullptr, &err));
    check(err, "clCreateBuffer");
    const cl_mem raw = keeper.get();
    EXPECT_EQ(references(raw), 1u);
    {
        Mem second = Mem::retain(raw);
        EXPECT_EQ(references(raw), 2u);
        Mem third(std::move(second));
        EXPECT_EQ(second.get(), nullptr);
        EXPECT_FALSE(second);
        EXPECT_EQ(third.get(), raw);
        EXPECT_EQ(references(raw), 2u);  // a move is not a new reference
        Mem fourth;
        fourth = std::move(third);
        EXPECT_EQ(references(raw), 2u);
        Mem& alias = fourth;
        fourth = std::move(alias);  // self-move keeps the reference
        EXPECT_EQ(fourth.get(), raw);
        EXPECT_EQ(references(raw), 2u);
    }
    EXPECT_EQ(references(raw), 1u);  // the scope's reference was released once
}

TEST(Handle, ResetAndReleaseOwnership) {
    const Context ctx = test::test_context();
    cl_int err = CL_SUCCESS;
    Mem keeper(clCreateBuffer(ctx.context(), CL_MEM_READ_WRITE, 64, nullptr, &err));
    check(err, "clCreateBuffer");
    const cl_mem raw = keeper.get();
    Mem other = Mem::retain(raw);
    EXPECT_EQ(references(raw), 2u);
    other.reset();
    EXPECT_EQ(references(raw), 1u);
    other = Mem::retain(raw);
    const cl_mem taken = other.release();  // no longer owned by other
    EXPECT_FALSE(other);
    EXPECT_EQ(references(raw), 2u);
    Mem back(taken);  // adopted again, released at the end
    EXPECT_EQ(references(raw), 2u);
}

TEST(Handle, MovedAssignmentReleasesTheOldHandle) {
    const Context ctx = test::test_context();
    cl_int err = CL_SUCCESS;
    Mem a(clCreateBuffer(ctx.context(), CL_MEM_READ_WRITE, 64, nullptr, &err));
    Mem b(clCreateBuffer(ctx.context(), CL_MEM_READ_WRITE, 64, nullptr, &err));
    const cl_mem raw_a = a.get();
    Mem watch_a = Mem::retain(raw_a);
    EXPECT_EQ(references(raw_a), 2u);
    a = std::move(b);  // a's old buffer loses this reference
    EXPECT_EQ(references(raw_a), 1u);
}

}  // namespace
}  // namespace luz
